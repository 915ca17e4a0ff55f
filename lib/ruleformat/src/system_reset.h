#pragma once
// Put a System back to its default state in place, element by element: `system = System{}` may
// build a temporary System on the stack, and a System is large (sizeof(fuzzy::System); see
// docs/engine.md), too large for a small thread's stack. Internal to ruleformat.

#include <stiffis/fuzzy/system.h>

namespace stiffis::ruleformat::detail {

void reset_system(fuzzy::System& system);

}  // namespace stiffis::ruleformat::detail
