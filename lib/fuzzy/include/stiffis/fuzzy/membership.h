#pragma once
// Membership functions of every MembershipKind, with MATLAB's formulas (trimf, trapmf, gaussmf,
// gauss2mf, gbellmf, sigmf) and IEC 61131-7 / fuzzylite point lists (flat beyond the end
// points). Pure functions of a validated System: no state, no heap, re-entrant. Cost: a few
// flops, one exp/pow for the curved kinds, a binary search for point lists.

#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {

/// Membership of `x` in `mf` (a term of `system`; point lists read system.points). For plotting
/// and for the engine alike. NaN in gives NaN out; the engine never passes NaN.
[[nodiscard]] Scalar membership(const System& system, const MembershipFunction& mf, Scalar x);

/// Membership of consequent `c` (hedge, then NOT) at `x`, for the output term it names.
[[nodiscard]] Scalar consequent_membership(const System& system, const Consequent& c, Scalar x);

/// Index of the term of `output` with the greatest membership at `x` (the first one on ties), or
/// -1 if the output has no terms. E.g. the stability class (less/moderate/high) of a crisp value.
[[nodiscard]] int dominant_term(const OutputVariable& output, const System& system, Scalar x);

/// True when the kind is piecewise linear (triangle, trapezoid, point list): the exact centroid
/// integrates those in closed form.
[[nodiscard]] inline bool is_piecewise_linear(MembershipKind kind) {
  return kind == MembershipKind::kTriangle || kind == MembershipKind::kTrapezoid ||
         kind == MembershipKind::kPointList;
}

}  // namespace stiffis::fuzzy
