#include "aggregated_set.h"

#include <algorithm>

#include <stiffis/fuzzy/membership.h>

namespace stiffis::studio {

std::vector<double> output_samples(const fuzzy::OutputVariable& out) {
  const double lo = static_cast<double>(out.range.min);
  const double hi = static_cast<double>(out.range.max);
  const bool cells = out.weighting == fuzzy::SampleWeighting::kMidpoint;
  const double n = static_cast<double>(out.sample_count);
  const double step = (hi - lo) / (cells ? n : n - 1);
  const double offset = cells ? 0.5 : 0.0;
  std::vector<double> xs(out.sample_count);
  for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = lo + (static_cast<double>(i) + offset) * step;
  return xs;
}

std::vector<double> aggregated_set(const fuzzy::System& system, const fuzzy::EvalReport& report,
                                   std::size_t output, const std::vector<double>& xs) {
  std::vector<double> ys(xs.size(), 0.0);
  fuzzy::Aggregation aggregation = fuzzy::Aggregation::kMax;  // validate(): all blocks agree
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const fuzzy::Rule& rule = system.rules[r];
    const double strength = static_cast<double>(report.rule_strength[r]);
    if (!(strength > 0)) continue;
    const fuzzy::RuleBlock& block = system.blocks[rule.block];
    aggregation = block.aggregation;
    for (std::size_t k = 0; k < rule.consequent_count; ++k) {
      const fuzzy::Consequent& c = rule.consequents[k];
      if (c.variable != output) continue;
      for (std::size_t i = 0; i < xs.size(); ++i) {
        const double mu = static_cast<double>(
            fuzzy::consequent_membership(system, c, static_cast<fuzzy::Scalar>(xs[i])));
        const double v =
            block.implication == fuzzy::Implication::kMin ? std::min(strength, mu) : strength * mu;
        double& y = ys[i];
        switch (aggregation) {
          case fuzzy::Aggregation::kMax:
            y = std::max(y, v);
            break;
          case fuzzy::Aggregation::kBoundedSum:
            y = std::min(1.0, y + v);
            break;
          case fuzzy::Aggregation::kNormalizedSum:
            y += v;
            break;
          case fuzzy::Aggregation::kProbabilisticOr:
            y = y + v - y * v;
            break;
        }
      }
    }
  }
  if (aggregation == fuzzy::Aggregation::kNormalizedSum) {
    const double top = std::max(1.0, *std::max_element(ys.begin(), ys.end()));
    for (double& y : ys) y /= top;
  }
  return ys;
}

}  // namespace stiffis::studio
