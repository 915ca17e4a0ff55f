#include "term_shape.h"

#include <limits>

#include <stiffis/fuzzy/membership.h>

namespace stiffis::cli {

double membership_at(const fuzzy::System& system, const fuzzy::MembershipFunction& mf, double x) {
  return static_cast<double>(fuzzy::membership(system, mf, static_cast<fuzzy::Scalar>(x)));
}

double term_position(const fuzzy::System& system, const fuzzy::MembershipFunction& mf,
                     fuzzy::Range range) {
  if (mf.kind == fuzzy::MembershipKind::kSingleton) return static_cast<double>(mf.params[0]);
  const double lo = static_cast<double>(range.min);
  const double hi = static_cast<double>(range.max);
  constexpr int kSamples = 1001;
  double weighted = 0.0;
  double total = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = lo + (hi - lo) * i / (kSamples - 1);
    const double mu = membership_at(system, mf, x);
    weighted += x * mu;
    total += mu;
  }
  return total > 0.0 ? weighted / total : 0.5 * (lo + hi);
}

double term_width(const fuzzy::System& system, const fuzzy::MembershipFunction& mf) {
  const auto p = [&](std::size_t i) { return static_cast<double>(mf.params[i]); };
  switch (mf.kind) {
    case fuzzy::MembershipKind::kTriangle:
      return p(2) - p(0);
    case fuzzy::MembershipKind::kTrapezoid:
      return p(3) - p(0);
    case fuzzy::MembershipKind::kGaussian:
      return 6 * p(1);
    case fuzzy::MembershipKind::kGaussian2:
      return (p(2) + 3 * p(3)) - (p(0) - 3 * p(1));
    case fuzzy::MembershipKind::kBell:
      return 2 * p(0);
    case fuzzy::MembershipKind::kSigmoid:
      return std::numeric_limits<double>::infinity();
    case fuzzy::MembershipKind::kSingleton:
      return 0;
    case fuzzy::MembershipKind::kPointList: {
      const fuzzy::Point* first = &system.points[mf.first_point];
      return static_cast<double>(first[mf.point_count - 1].x) - static_cast<double>(first[0].x);
    }
  }
  return 0;
}

}  // namespace stiffis::cli
