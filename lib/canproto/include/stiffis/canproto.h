#pragma once
// stiffis::canproto: the CAN wire protocol (IDs, layout, CRC, message codec), independent of
// any CAN driver.

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>
