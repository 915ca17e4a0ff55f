#pragma once
// The fuzzy connectives as branch-light inline functions, shared by the engine and its tests.
// All take and return memberships in [0, 1] (aggregations may exceed 1 only for kNormalizedSum,
// whose normalisation cancels in every defuzzifier, see engine.h). Each is O(1) (hedges: one
// pow at most), without state or heap, so re-entrant; no error cases (NaN in gives NaN out).

#include <cmath>

#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {

/// max(a, b) that maps onto one vector instruction (never fed NaN by the engine).
[[nodiscard]] inline Scalar max_of(Scalar a, Scalar b) {
  return a < b ? b : a;
}
/// min(a, b), see max_of.
[[nodiscard]] inline Scalar min_of(Scalar a, Scalar b) {
  return b < a ? b : a;
}

/// T-norm for AND: min, algebraic product, or bounded difference max(0, a + b - 1).
[[nodiscard]] inline Scalar apply_and(AndOperator op, Scalar a, Scalar b) {
  switch (op) {
    case AndOperator::kMin:
      return min_of(a, b);
    case AndOperator::kProduct:
      return a * b;
    case AndOperator::kBoundedDifference:
      return max_of(Scalar(0), a + b - Scalar(1));
  }
  return min_of(a, b);
}

/// S-norm for OR: max, probabilistic or a + b - ab, or bounded sum min(1, a + b).
[[nodiscard]] inline Scalar apply_or(OrOperator op, Scalar a, Scalar b) {
  switch (op) {
    case OrOperator::kMax:
      return max_of(a, b);
    case OrOperator::kProbabilisticOr:
      return a + b - a * b;
    case OrOperator::kBoundedSum:
      return min_of(Scalar(1), a + b);
  }
  return max_of(a, b);
}

/// Implication of a rule of firing strength `strength` on consequent membership `mu`.
[[nodiscard]] inline Scalar apply_implication(Implication op, Scalar strength, Scalar mu) {
  return op == Implication::kMin ? min_of(strength, mu) : strength * mu;
}

/// Accumulates `mu` into `acc`. kNormalizedSum accumulates the plain sum (see engine.h).
[[nodiscard]] inline Scalar apply_aggregation(Aggregation op, Scalar acc, Scalar mu) {
  switch (op) {
    case Aggregation::kMax:
      return max_of(acc, mu);
    case Aggregation::kBoundedSum:
      return min_of(Scalar(1), acc + mu);
    case Aggregation::kNormalizedSum:
      return acc + mu;
    case Aggregation::kProbabilisticOr:
      return acc + mu - acc * mu;
  }
  return max_of(acc, mu);
}

/// Hedge as a power of the membership: very = mu^2, somewhat = sqrt(mu), ... (exact products
/// where the power is 2, as fuzzylite's Very; pow otherwise).
[[nodiscard]] inline Scalar apply_hedge(Hedge hedge, Scalar mu) {
  switch (hedge) {
    case Hedge::kNone:
      return mu;
    case Hedge::kSomewhat:
      return std::sqrt(mu);
    case Hedge::kVery:
      return mu * mu;
    case Hedge::kExtremely:
      return mu * mu * mu;
    case Hedge::kVeryVery: {
      const Scalar sq = mu * mu;
      return sq * sq;
    }
  }
  return mu;
}

}  // namespace stiffis::fuzzy
