#include "axis_ticks.h"

#include <cmath>
#include <cstdio>

namespace stiffis::cli::plot {

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  const double span = hi - lo;
  if (!(span > 0) || !std::isfinite(span)) {
    ticks.push_back(lo);
    return ticks;
  }
  const double raw = span / std::max(target, 2);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  const double eps = 1e-9 * span;
  const double first = std::ceil((lo - eps) / step) * step;
  for (int k = 0; k < 1000; ++k) {
    double v = first + k * step;
    if (v > hi + eps) break;
    if (std::fabs(v) < 1e-12 * step) v = 0;  // print 0, not -1.2e-17
    ticks.push_back(v);
  }
  return ticks;
}

std::string tick_label(double value, double step) {
  int decimals = 0;
  if (step > 0) {
    // Decimals needed to write the step exactly, up to 10 (2.5e-3 -> 4).
    for (; decimals < 10; ++decimals) {
      const double scaled = step * std::pow(10.0, decimals);
      if (std::fabs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
    }
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace stiffis::cli::plot
