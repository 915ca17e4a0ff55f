#include <stiffis/cycle/latency_histogram.h>

#include <bit>
#include <cmath>
#include <limits>

namespace stiffis::cycle {

namespace {
constexpr std::uint64_t kSubBuckets = std::uint64_t{1} << LatencyHistogram::kSubBucketBits;
}  // namespace

std::size_t LatencyHistogram::bucket_of(std::uint64_t value_ns) {
  if (value_ns < 2 * kSubBuckets) return static_cast<std::size_t>(value_ns);
  // value = m << e with m in [32, 64): bucket e * 32 + m.
  const unsigned exponent = static_cast<unsigned>(std::bit_width(value_ns)) - kSubBucketBits - 1;
  const auto index = static_cast<std::size_t>(exponent * kSubBuckets + (value_ns >> exponent));
  return index < kBucketCount ? index : kBucketCount - 1;  // beyond the range: the last bucket
}

std::uint64_t LatencyHistogram::bucket_upper_edge(std::size_t index) {
  if (index < 2 * kSubBuckets) return index;
  if (index >= kBucketCount - 1) return UINT64_MAX;  // the last bucket holds the rest of uint64
  const std::uint64_t exponent = index / kSubBuckets - 1;
  const std::uint64_t mantissa = index - exponent * kSubBuckets;
  if (mantissa + 1 >= (std::uint64_t{1} << (64 - exponent))) return UINT64_MAX;
  return ((mantissa + 1) << exponent) - 1;
}

void LatencyHistogram::record(std::uint64_t value_ns) {
  BucketCount& bucket = buckets_[bucket_of(value_ns)];
  // Saturate rather than wrap: a wrapped bucket would hide its values from every percentile.
  if (bucket != std::numeric_limits<BucketCount>::max()) ++bucket;
  ++count_;
  if (value_ns < min_) min_ = value_ns;
  if (value_ns > max_) max_ = value_ns;
}

void LatencyHistogram::reset() {
  *this = LatencyHistogram{};
}

std::uint64_t LatencyHistogram::percentile(double fraction) const {
  if (count_ == 0) return 0;
  if (!(fraction > 0.0)) return min();
  if (fraction > 1.0) fraction = 1.0;
  // Rank of the value sought, 1-based: ceil(fraction * count), at least 1.
  auto rank = static_cast<std::uint64_t>(std::ceil(fraction * static_cast<double>(count_)));
  if (rank == 0) rank = 1;
  if (rank > count_) rank = count_;
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < kBucketCount; ++i) {
    seen += buckets_[i];
    if (seen >= rank) {
      const std::uint64_t edge = bucket_upper_edge(i);
      return edge < max_ ? edge : max_;
    }
  }
  return max_;
}

}  // namespace stiffis::cycle
