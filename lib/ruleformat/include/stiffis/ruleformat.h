#pragma once
// stiffis::ruleformat: FCL and MATLAB .fis rule files read into and written from a fuzzy::System,
// without heap, exceptions or OS calls. One include for the whole module; each header below
// states its contract.

#include <stiffis/ruleformat/fcl.h>         // load_fcl, write_fcl
#include <stiffis/ruleformat/fis.h>         // load_fis, write_fis
#include <stiffis/ruleformat/ruleformat.h>  // by file extension, format_diagnostic
#include <stiffis/ruleformat/sink.h>        // TextSink, BufferSink
#include <stiffis/ruleformat/text.h>        // numbers and words as the readers take them
#include <stiffis/ruleformat/units.h>       // variable units carried in comments
