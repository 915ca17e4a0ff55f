#include "system_reset.h"

namespace stiffis::ruleformat::detail {

void reset_system(fuzzy::System& system) {
  system.name = fuzzy::Name{};
  for (auto& input : system.inputs) input = fuzzy::InputVariable{};  // ~1 KB temporary each
  system.input_count = 0;
  for (auto& output : system.outputs) output = fuzzy::OutputVariable{};
  system.output_count = 0;
  for (auto& block : system.blocks) block = fuzzy::RuleBlock{};
  system.block_count = 0;
  for (auto& rule : system.rules) rule = fuzzy::Rule{};
  system.rule_count = 0;
  for (auto& point : system.points) point = fuzzy::Point{};
  system.point_count = 0;
}

}  // namespace stiffis::ruleformat::detail
