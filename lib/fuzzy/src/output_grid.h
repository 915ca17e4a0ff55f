#pragma once
// Internal to the engine (not part of the contract): what reset() and evaluate() must agree on
// about an output: its sample grid, the padded row stride of its cached samples, its default
// value, and the two constant slots after the fuzzified memberships.

#include <stiffis/fuzzy/system.h>

#include <cstddef>

namespace stiffis::fuzzy::detail {

/// The sample grid of a sampled defuzzifier: x_i = lo + (i + offset) * step, i in [0, n).
struct Grid {
  Scalar lo = 0;
  Scalar hi = 0;
  Scalar step = 0;
  Scalar offset = 0;
  std::uint32_t n = 0;
  [[nodiscard]] Scalar x(std::size_t i) const {
    return lo + (static_cast<Scalar>(i) + offset) * step;
  }
};

/// kMidpoint: N cells sampled at their midpoints; otherwise N points including both ends.
[[nodiscard]] inline Grid grid_of(const OutputVariable& out) {
  Grid g;
  g.lo = out.range.min;
  g.hi = out.range.max;
  g.n = out.sample_count;
  if (out.weighting == SampleWeighting::kMidpoint) {
    g.step = (out.range.max - out.range.min) / static_cast<Scalar>(g.n);
    g.offset = Scalar(0.5);
  } else {
    g.step = (out.range.max - out.range.min) / static_cast<Scalar>(g.n - 1);
  }
  return g;
}

/// Samples per cached row: n rounded up to whole vector blocks (the tail is zero).
[[nodiscard]] inline std::size_t padded(std::size_t n) {
  return (n + kSampleBlock - 1) / kSampleBlock * kSampleBlock;
}

/// The value of DefaultPolicy kValue, else the range midpoint (kKeepLast before any value).
[[nodiscard]] inline Scalar default_of(const OutputVariable& out) {
  return out.default_policy == DefaultPolicy::kValue ? out.default_value
                                                     : (out.range.min + out.range.max) / Scalar(2);
}

/// Scratch::fuzzified slots that always read 1 and 0: the padding of folded AND / OR chains.
inline constexpr std::size_t kOneSlot = kMaxInputs * kMaxTermsPerVariable;
inline constexpr std::size_t kZeroSlot = kOneSlot + 1;

}  // namespace stiffis::fuzzy::detail
