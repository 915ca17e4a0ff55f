#pragma once
// Words that cannot name a variable, term, rule block or system: the FCL reader reads them as
// keywords or hedges where a name may stand, so a term called NOT could never be used and one
// called `very` would make `IS very very` ambiguous. The .fis reader refuses them too, because
// what it reads must convert to FCL. Internal to ruleformat.

#include <string_view>

namespace stiffis::ruleformat::detail {

/// Why `name` is reserved ("a keyword of FCL", "a hedge", ...), or nullptr when it may be used.
/// Case-insensitive, as FCL keywords are.
[[nodiscard]] const char* reserved_as(std::string_view name);

}  // namespace stiffis::ruleformat::detail
