#pragma once
// Internal to the engine (not part of the contract): the abscissas where an aggregated set may
// bend or jump, collected from the terms, then sorted and deduplicated. Shared by the exact
// integrator (aggregate.cpp) and the piecewise-linear walks (linear_envelope.cpp).

#include <stiffis/fuzzy/capacity.h>

#include <array>
#include <cstddef>

namespace stiffis::fuzzy::detail {

/// Up to `Capacity` interior breakpoints of [lo, hi]. The one overflow rule: a point past the
/// capacity is dropped and `overflow` set, so a caller whose result needs every breakpoint can
/// fall back to a method that does not (the exact integrator refines by quadrature instead).
/// No heap; the array is not zeroed (it lives on the stack of evaluate()).
template <std::size_t Capacity>
struct Breakpoints {
  std::array<Scalar, Capacity> x;  // [0, count) in use
  std::size_t count = 0;
  bool overflow = false;
  Scalar lo = 0, hi = 0;

  /// Keep v if it splits the range (strictly inside; NaN never does). O(1).
  void add(Scalar v) {
    if (!(v > lo && v < hi)) return;
    if (count == Capacity) {
      overflow = true;
      return;
    }
    x[count++] = v;
  }

  /// Ascending, without repeats. Insertion sort, O(count^2) worst case: the terms of a variable
  /// are usually declared in order, so the input is nearly sorted and the cost near O(count).
  void sort_unique() {
    for (std::size_t i = 1; i < count; ++i) {
      const Scalar v = x[i];
      std::size_t j = i;
      for (; j > 0 && x[j - 1] > v; --j) x[j] = x[j - 1];
      x[j] = v;
    }
    std::size_t out = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (out == 0 || x[i] != x[out - 1]) x[out++] = x[i];
    }
    count = out;
  }
};

}  // namespace stiffis::fuzzy::detail
