#include "term_shape.h"

#include "fuzzy/membership.h"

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

}  // namespace stiffis::cli
