#pragma once
// Internal to the engine (not part of the contract): centroid moments of a max-aggregated set of
// piecewise-linear output terms (triangle, trapezoid, point list), each clipped (min) or scaled
// (product) by one level, computed segment by segment in closed form.
//
// The aggregated set is piecewise linear with breakpoints at the terms' vertices, the clip
// crossings and the pairwise crossings of the implied terms. On each linear piece the sampled
// sums sum(mu_i) and sum(i mu_i) over the evenly spaced samples that fall in it are arithmetic
// series, and the integrals of mu and x mu are those of a line, so both centroids cost
// O(pieces) instead of O(samples). The sampled result is the same definition as summing every
// sample (MATLAB's evalfis); only the rounding differs. Samples that sit exactly on a piece
// boundary (where a vertical flank may jump) and the two end samples are evaluated pointwise
// from the term formulas, as the per-sample path does.
//
// Cost: an insertion sort of B breakpoints (<= 4 per triangle or trapezoid, <= 2 per
// point-list vertex) plus O(B x T) line evaluations for T active terms, independent of the
// sample count. Stack: about 1 KiB. No heap, every loop bounded by the capacities.

#include <cstddef>

#include "fuzzy/aggregate.h"
#include "fuzzy/system.h"

namespace stiffis::fuzzy::detail {

/// One active output term: x -> implication(level, membership(mf, x)).
struct LinearTerm {
  const MembershipFunction* mf;  ///< triangle, trapezoid or point list
  Scalar level;                  ///< clip level or scale factor, in (0, 1]
  const Scalar* row;             ///< cached samples m(x_i) of this term, or nullptr
};

/// The sample grid x_i = lo + (i + offset) step, i in [0, n), n >= 2.
struct SampleGrid {
  Scalar lo = 0;           ///< range minimum
  Scalar step = 0;         ///< spacing
  Scalar offset = 0;       ///< 0 (end points) or 0.5 (cell midpoints)
  std::size_t n = 0;       ///< samples
  bool trapezoid = false;  ///< trapezoid-rule weights (end samples weigh one half)
};

/// Sampled moments in index space: area = sum w_i mu_i, moment = sum w_i i mu_i.
struct SampleSums {
  Scalar area = 0;    ///< sum of weighted samples
  Scalar moment = 0;  ///< sum of index-weighted samples
};

/// True when every kind can take the closed-form path.
[[nodiscard]] bool all_piecewise_linear(const LinearTerm* terms, std::size_t count);

/// Exact integrals of the max-aggregated set over [lo, hi].
[[nodiscard]] Moments linear_exact_moments(const System& system, const LinearTerm* terms,
                                           std::size_t count, Implication implication, Scalar lo,
                                           Scalar hi);

/// Sampled sums of the max-aggregated set on `grid` (range [lo, hi]).
[[nodiscard]] SampleSums linear_sample_sums(const System& system, const LinearTerm* terms,
                                            std::size_t count, Implication implication,
                                            const SampleGrid& grid, Scalar hi);

}  // namespace stiffis::fuzzy::detail
