#pragma once
// stiffis::node: the portable controller node (sample assembly, receive cycle, supervision,
// the answer's wire mapping, the ADVICE posture hint) and the interfaces its driver implements.

#include <stiffis/node/advice.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/clock.h>
#include <stiffis/node/frame_sink.h>
#include <stiffis/node/log.h>
#include <stiffis/node/receive_cycle.h>
#include <stiffis/node/rule_source.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/node/shared_state.h>
#include <stiffis/node/supervisor.h>
