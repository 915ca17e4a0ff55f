#pragma once
// Put a System back to its default state in place, element by element (a `system = System{}`
// may build a ~40 KB temporary on the stack). Internal to ruleformat.

#include <stiffis/fuzzy/system.h>

namespace stiffis::ruleformat::detail {

void reset_system(fuzzy::System& system);

}  // namespace stiffis::ruleformat::detail
