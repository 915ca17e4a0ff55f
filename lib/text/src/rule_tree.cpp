#include "rule_tree.h"

namespace stiffis::ruleformat::detail {

bool build_rule_tree(const fuzzy::Rule& rule, RuleTree& tree) {
  std::array<std::uint8_t, fuzzy::kMaxRuleTokens> stack{};
  std::size_t depth = 0;
  if (rule.token_count == 0 || rule.token_count > fuzzy::kMaxRuleTokens) return false;
  for (std::uint8_t i = 0; i < rule.token_count; ++i) {
    tree.left[i] = kNoChild;
    tree.right[i] = kNoChild;
    switch (rule.tokens[i].kind) {
      case fuzzy::TokenKind::kTerm:
        break;
      case fuzzy::TokenKind::kNot:
        if (depth < 1) return false;
        tree.left[i] = stack[--depth];
        break;
      case fuzzy::TokenKind::kAnd:
      case fuzzy::TokenKind::kOr:
        if (depth < 2) return false;
        tree.right[i] = stack[--depth];
        tree.left[i] = stack[--depth];
        break;
    }
    stack[depth++] = i;
  }
  if (depth != 1) return false;
  tree.root = stack[0];
  return true;
}

}  // namespace stiffis::ruleformat::detail
