#pragma once
// Internal to the engine (not part of the contract): the conclusions of the rules about one
// output, in rule order, for reset()'s analysis and evaluate()'s aggregation alike.

#include <stiffis/fuzzy/system.h>

#include <cstddef>

namespace stiffis::fuzzy::detail {

/// Calls visit(r, block, consequent) for every consequent about output o, rule r first to last;
/// stops early when visit returns false. Returns false when it stopped. O(rules x consequents).
template <class Visit>
bool for_each_conclusion(const System& system, std::size_t o, Visit&& visit) {
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const Rule& rule = system.rules[r];
    const RuleBlock& block = system.blocks[rule.block];
    for (std::size_t c = 0; c < rule.consequent_count; ++c) {
      if (rule.consequents[c].variable != o) continue;
      if (!visit(r, block, rule.consequents[c])) return false;
    }
  }
  return true;
}

}  // namespace stiffis::fuzzy::detail
