#pragma once
// Internal to the engine (not part of the contract): the aggregated fuzzy set of one output,
// described as a list of rule contributions, and the integrals the defuzzifiers need.

#include <stiffis/fuzzy/engine.h>

#include <array>
#include <cstddef>

namespace stiffis::fuzzy::detail {

/// One implied consequent: x -> implication(strength, shape(term(x))).
/// No default initialisers: AggregatedSet lives on the stack of every evaluate() and zeroing
/// kMaxRules of them would cost more than the inference; only [0, count) is ever read.
struct Contribution {
  const MembershipFunction* mf;  ///< the output term's shape
  Scalar strength;               ///< firing strength (or max over rules, see AggregatedSet)
  Implication implication;       ///< clip or scale
  Hedge hedge;                   ///< power applied to the term membership
  bool negated;                  ///< 1 - hedged membership
};

/// The aggregated set of one output: aggregation over contributions[0 .. count) in rule order.
/// For kMax aggregation of plain consequents, one contribution per term carries the greatest
/// strength of its rules (exact: implication is monotone in the strength).
struct AggregatedSet {
  const System* system = nullptr;                     ///< for point lists
  Aggregation aggregation = Aggregation::kMax;        ///< accumulation
  std::array<Contribution, kMaxRules> contributions;  ///< active ones (<= 1 per rule)
  std::size_t count = 0;                              ///< contributions in use

  /// Membership of the aggregated set at x (on the fly, no cache).
  [[nodiscard]] Scalar at(Scalar x) const;
};

/// Integral of mu(x) and of x mu(x) over [lo, hi].
struct Moments {
  Scalar area = 0;    ///< integral of mu
  Scalar moment = 0;  ///< integral of x mu
};

/// Exact moments of `set` over [lo, hi]: closed form when every contribution is piecewise
/// linear and unhedged and the aggregation is max or a sum (breakpoints: term vertices, clip
/// crossings, and crossings between contributions); otherwise Gauss-Kronrod 7/15 adaptive
/// quadrature between the same breakpoints, to about 1e-13 of the range scale, within a fixed
/// budget of subdivisions. Stack use: a few KiB. No heap.
[[nodiscard]] Moments exact_moments(const AggregatedSet& set, Scalar lo, Scalar hi);

}  // namespace stiffis::fuzzy::detail
