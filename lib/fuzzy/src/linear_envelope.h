#pragma once
// Internal to the engine (not part of the contract): the sampled centroid sums of a
// max-aggregated set of piecewise-linear output terms (triangle, trapezoid, point list), each
// clipped (min) or scaled (product) by one level, computed segment by segment in closed form;
// and the exact-centroid table of clipped such terms.
//
// The aggregated set is piecewise linear with breakpoints at the terms' vertices, the clip
// crossings and the pairwise crossings of the implied terms. On each linear piece the sampled
// sums sum(mu_i) and sum(i mu_i) over the evenly spaced samples that fall in it are arithmetic
// series, so the sampled centroid costs O(pieces) instead of O(samples). The sampled result is the
// same definition as summing every sample (MATLAB's evalfis); only the rounding differs. Samples
// that sit exactly on a piece boundary (where a vertical flank may jump) and the two end samples
// are evaluated pointwise from the term formulas, as the per-sample path does.
//
// Cost: an insertion sort of B breakpoints (<= 4 per triangle or trapezoid, <= 2 per
// point-list vertex) plus O(B x T) line evaluations for T active terms, independent of the
// sample count. Stack: about 1 KiB. No heap, every loop bounded by the capacities.
//
// The exact centroid of clipped terms has a cheaper form, prepared once per System: pointwise
// max(a_1..a_K) = sum over non-empty subsets S of (-1)^(|S|+1) min(a_t, t in S), and
// min_t min(s_t, m_t(x)) = min(min_t s_t, g_S(x)) with g_S = min_t m_t, a fixed polyline. So
// the integrals of the aggregated set are a signed sum, over the subsets whose terms overlap,
// of integrals of one fixed polyline clipped at one level; each of its pieces clipped at s has
// closed-form moments that are polynomials in t = clamp((s - f_low) / (f_high - f_low), 0, 1)
// with coefficients computed at reset(). Terms that never overlap three at a time (the usual
// fuzzy partition) give K singletons plus the neighbour pairs.

#include <stiffis/fuzzy/system.h>

#include <cstddef>

#include "aggregate.h"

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

/// Scalars per piece of an exact-centroid table.
inline constexpr std::size_t kExactPieceScalars = 10;

/// Writes the exact-centroid table of `out` (every term piecewise linear; clipped with min,
/// aggregated with max) into table[0 .. capacity): one header Scalar per subset of terms
/// whose common support is not empty (term mask | pieces << 8), then its pieces. Returns the
/// Scalars written and sets `groups`, or returns 0 (and the engine keeps the piece walk) when a
/// term is not piecewise linear, the table needs more than `capacity` or one subset more than
/// 96 pieces. Cost: O(2^terms x vertices) at reset(); stack about 4 KiB; no heap.
[[nodiscard]] std::size_t prepare_exact_table(const System& system, const OutputVariable& out,
                                              Scalar* table, std::size_t capacity,
                                              std::size_t& groups);

/// Exact integrals over the output's range of max_t min(level[t], m_t(x)) from a table written
/// by prepare_exact_table; level[t] in [0, 1] per term. Cost: about 40 instructions per piece,
/// a subset whose smallest level is 0 skipped; no division, no heap.
[[nodiscard]] Moments exact_table_moments(const Scalar* table, std::size_t groups,
                                          const Scalar* level);

/// Sampled sums of the max-aggregated set on `grid` (range [lo, hi]).
[[nodiscard]] SampleSums linear_sample_sums(const System& system, const LinearTerm* terms,
                                            std::size_t count, Implication implication,
                                            const SampleGrid& grid, Scalar hi);

}  // namespace stiffis::fuzzy::detail
