#pragma once
// The tree behind a rule's RPN antecedent, for writers that print infix (FCL) or need a flat
// list of conditions (.fis). Internal to stiffis::text. Fixed size, no heap.

#include <array>
#include <cstdint>

#include <stiffis/fuzzy/system.h>

namespace stiffis::ruleformat::detail {

inline constexpr std::uint8_t kNoChild = 0xff;

struct RuleTree {
  std::array<std::uint8_t, fuzzy::kMaxRuleTokens> left{};   ///< operand (kNot) or left operand
  std::array<std::uint8_t, fuzzy::kMaxRuleTokens> right{};  ///< right operand (kAnd / kOr)
  std::uint8_t root = kNoChild;                             ///< index of the last token
};

/// Build the tree of `rule`'s tokens. False when the RPN is malformed (stack under/overflow or
/// more than one value left), which fuzzy::validate() refuses as well.
[[nodiscard]] bool build_rule_tree(const fuzzy::Rule& rule, RuleTree& tree);

}  // namespace stiffis::ruleformat::detail
