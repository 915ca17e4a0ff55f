#include "sim/latency_stats.h"

#include <algorithm>
#include <cmath>

namespace stiffis::hostsim {

std::int64_t LatencyStats::percentile_ns(double p) const {
  if (values_ns_.empty()) return 0;
  std::vector<std::int64_t> sorted = values_ns_;
  // Nearest rank: the smallest value with at least p% of the values at or below it.
  const double rank = std::ceil(p / 100.0 * static_cast<double>(sorted.size()));
  const auto index =
      static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(sorted.size()))) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(index),
                   sorted.end());
  return sorted[index];
}

std::int64_t LatencyStats::max_ns() const {
  if (values_ns_.empty()) return 0;
  return *std::max_element(values_ns_.begin(), values_ns_.end());
}

}  // namespace stiffis::hostsim
