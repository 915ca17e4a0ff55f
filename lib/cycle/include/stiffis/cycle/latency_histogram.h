#pragma once
// A fixed-size, log-linear histogram of durations in nanoseconds, for the cycle's compute time
// and wake-up latency (p50 / p99 / max without storing samples and without heap).
//
// Values below 64 ns are exact; above, each power of two is split into 32 buckets, so a reported
// percentile is the upper edge of its bucket: never below the true value, at most 1/32 (3.1 %)
// above it, and never above the recorded maximum. count, min and max are exact.
//
// Range: the buckets cover every value below 2^STIFFIS_LATENCY_RANGE_BITS ns (default 64: all
// of uint64, 1,920 buckets, 15 KiB); a value at or above it lands in the last bucket, whose upper
// edge is UINT64_MAX, so a percentile there reads the recorded maximum. A microcontroller build
// sets 24 (16.8 ms, 640 buckets, 5 KiB: far beyond any deadline of the cycle).
//
// Bucket width: STIFFIS_LATENCY_BUCKET_BITS (default 64; a microcontroller build sets 32, which
// halves the size). A 32-bit bucket saturates at UINT32_MAX instead of wrapping: at one value per
// 2 ms UR period that takes 99 days in one bucket, after which percentiles lean towards the
// buckets that still count. count, min and max stay 64-bit and exact.
//
// Cost: record() is O(1) (a bit_width and an increment); percentile() is O(kBucketCount).
// Memory: fixed size (kBucketCount counters of BucketCount), no heap: keep it static or inside a
// longer-lived object rather than on a small stack. Errors: none (every uint64 value has a
// bucket). Not thread-safe: one writer, read it after the writer stopped (or from the writer
// itself).

#include <array>
#include <cstdint>
#include <type_traits>

namespace stiffis::cycle {

#ifndef STIFFIS_LATENCY_RANGE_BITS
#define STIFFIS_LATENCY_RANGE_BITS 64
#endif
#ifndef STIFFIS_LATENCY_BUCKET_BITS
#define STIFFIS_LATENCY_BUCKET_BITS 64
#endif

class LatencyHistogram {
 public:
  static constexpr unsigned kSubBucketBits = 5;  ///< 32 buckets per octave
  /// Values below 2^kRangeBits ns have buckets of their own; larger ones share the last.
  static constexpr unsigned kRangeBits = STIFFIS_LATENCY_RANGE_BITS;
  static_assert(kRangeBits > kSubBucketBits + 1 && kRangeBits <= 64, "6 < range bits <= 64");
  static constexpr std::size_t kBucketCount =
      (kRangeBits - kSubBucketBits) * 32 + 32;  ///< up to 2^kRangeBits - 1, and one beyond
  static_assert(STIFFIS_LATENCY_BUCKET_BITS == 32 || STIFFIS_LATENCY_BUCKET_BITS == 64,
                "bucket bits: 32 or 64");
  /// One bucket's counter: 64-bit by default, 32-bit (saturating) where RAM is scarce.
  using BucketCount =
      std::conditional_t<STIFFIS_LATENCY_BUCKET_BITS == 32, std::uint32_t, std::uint64_t>;

  /// Add one duration (ns).
  void record(std::uint64_t value_ns);
  /// Forget everything recorded.
  void reset();

  [[nodiscard]] std::uint64_t count() const { return count_; }                ///< values recorded
  [[nodiscard]] std::uint64_t min() const { return count_ == 0 ? 0 : min_; }  ///< exact, ns
  [[nodiscard]] std::uint64_t max() const { return max_; }                    ///< exact, ns
  /// The smallest bucket edge at or above `fraction` (0..1) of the values, in ns, capped at
  /// max(); 0 when empty. percentile(0.5) is the median, percentile(0.99) the p99.
  [[nodiscard]] std::uint64_t percentile(double fraction) const;

  /// Bucket of `value_ns` and the largest value in bucket `index` (exposed for tests).
  [[nodiscard]] static std::size_t bucket_of(std::uint64_t value_ns);
  [[nodiscard]] static std::uint64_t bucket_upper_edge(std::size_t index);

 private:
  std::array<BucketCount, kBucketCount> buckets_{};
  std::uint64_t count_ = 0;
  std::uint64_t min_ = UINT64_MAX;
  std::uint64_t max_ = 0;
};

}  // namespace stiffis::cycle
