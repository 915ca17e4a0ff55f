#pragma once
// The studio page's view of a loaded System as JSON (the `model()` of studio_core.js): variables
// with ranges and terms (shape name and parameters), output settings, every rule as text and as
// one term per input, and whether the rule base is a full grid (one rule per combination of
// input terms, as the shipped 3x3x3), which the page shows as tables. Host code: allocates.
// Cost: O(rules x inputs) plus the terms' parameters; the grid check O(rules x inputs).

#include <cstddef>
#include <string_view>
#include <vector>

#include <stiffis/fuzzy/system.h>
#include "json_writer.h"

namespace stiffis::studio {

/// The JSON name of a membership shape: "triangle", "trapezoid", "gaussian", "gaussian2", "bell",
/// "sigmoid", "singleton" or "points".
[[nodiscard]] std::string_view shape_name(fuzzy::MembershipKind kind);

/// Parameters a shape takes (points: 2 per vertex, x then y, so that depends on the term).
[[nodiscard]] std::size_t parameter_count(const fuzzy::MembershipFunction& mf);

/// True when every rule is a plain conjunction naming every input, rule weights are all 1, each
/// concludes each output once, and each combination of input terms has exactly one rule.
[[nodiscard]] bool is_grid(const fuzzy::System& system);

/// The whole model object (see studio_core.js's model()).
void write_model(const fuzzy::System& system, JsonWriter& json);

}  // namespace stiffis::studio
