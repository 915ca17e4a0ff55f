// libFuzzer target: the .fcl reader and writer (see rule_file_round_trip.h).
#include "rule_file_round_trip.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return stiffis::fuzz::rule_file_round_trip(stiffis::ruleformat::RuleFormat::kFcl, data, size);
}
