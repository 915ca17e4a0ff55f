#pragma once
// Where an output term sits on its axis: the centroid of its membership over the output's range,
// by the engine's exact integration. Ranks terms low to high whatever order they are declared in
// (the STATUS stability class, cycle/rule_set.h). Cost: closed form for piecewise-linear terms
// (O(vertices)), a bounded Gauss-Kronrod quadrature for curved ones; meant for load time, not
// the cycle. No heap, no state: re-entrant.

#include <cstddef>

#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {

/// Centroid of term `term` of `output` (a validated output of `system`) over output.range; a
/// singleton's value. False (and `centroid` untouched) when the term has no area in the range.
[[nodiscard]] bool term_centroid(const System& system, const OutputVariable& output,
                                 std::size_t term, Scalar& centroid);

}  // namespace stiffis::fuzzy
