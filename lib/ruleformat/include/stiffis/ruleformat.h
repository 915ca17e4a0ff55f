#pragma once
// stiffis::ruleformat: FCL and MATLAB .fis rule files read into a fuzzy::System, without heap,
// exceptions or OS calls (the writers, which format numbers, are stiffis::text: stiffis/text.h).
// One include for the whole module; each header below states its contract.

#include <stiffis/ruleformat/fcl.h>         // load_fcl
#include <stiffis/ruleformat/fis.h>         // load_fis
#include <stiffis/ruleformat/ruleformat.h>  // load by file extension
#include <stiffis/ruleformat/sink.h>        // TextSink, BufferSink
#include <stiffis/ruleformat/text.h>        // numbers and words as the readers take them
#include <stiffis/ruleformat/units.h>       // variable units carried in comments
