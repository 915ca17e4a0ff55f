#pragma once
// Order statistics of a series of durations (latency, compute time): count, p50, p99, max.
// Host side: every value is kept (8 bytes per sample), percentiles are exact (nearest rank).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace stiffis::hostsim {

class LatencyStats {
 public:
  /// Reserve room for `expected` values (avoids reallocating during the run).
  void reserve(std::size_t expected) { values_ns_.reserve(expected); }
  /// Record one duration, ns.
  void add(std::int64_t value_ns) { values_ns_.push_back(value_ns); }
  /// Values recorded.
  [[nodiscard]] std::size_t count() const { return values_ns_.size(); }
  /// Nearest-rank percentile (0 < p <= 100) in ns; 0 when empty.
  [[nodiscard]] std::int64_t percentile_ns(double p) const;
  /// Largest value, ns; 0 when empty.
  [[nodiscard]] std::int64_t max_ns() const;

 private:
  std::vector<std::int64_t> values_ns_;
};

}  // namespace stiffis::hostsim
