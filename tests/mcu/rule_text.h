#pragma once
// The shipped rule file, rules/ur5e_stability.fcl, as a constant in flash: the board's "storage
// for the rule text". Generated at configure time from the file (rule_text.cpp.in).

#include <string_view>

namespace stiffis::mcu_test {

/// The text of rules/ur5e_stability.fcl.
[[nodiscard]] std::string_view shipped_rule_text();

}  // namespace stiffis::mcu_test
