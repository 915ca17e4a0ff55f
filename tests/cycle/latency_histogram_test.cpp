// LatencyHistogram: exact count/min/max, percentiles within one bucket (<= 1/32 above the true
// order statistic, never below), bucket edges contiguous over all of uint64, no heap. Built
// twice: with the default range (all of uint64) and as the mcu presets build it (2^24 ns).
#include <stiffis/cycle/latency_histogram.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include "allocation_counter.h"

namespace stiffis::cycle {
namespace {

TEST(LatencyHistogram, EmptyReportsZero) {
  const auto h = std::make_unique<LatencyHistogram>();
  EXPECT_EQ(h->count(), 0u);
  EXPECT_EQ(h->min(), 0u);
  EXPECT_EQ(h->max(), 0u);
  EXPECT_EQ(h->percentile(0.5), 0u);
  EXPECT_EQ(h->percentile(0.99), 0u);
}

TEST(LatencyHistogram, SmallValuesAreExact) {
  const auto h = std::make_unique<LatencyHistogram>();
  for (std::uint64_t v = 1; v <= 63; ++v) h->record(v);
  EXPECT_EQ(h->count(), 63u);
  EXPECT_EQ(h->min(), 1u);
  EXPECT_EQ(h->max(), 63u);
  EXPECT_EQ(h->percentile(0.5), 32u);  // rank ceil(31.5) = 32
  EXPECT_EQ(h->percentile(1.0), 63u);
  EXPECT_EQ(h->percentile(1.0 / 63.0), 1u);
}

TEST(LatencyHistogram, BucketsAreContiguousAndMonotonic) {
  // Each bucket's upper edge + 1 is the first value of the next bucket, across all of uint64.
  for (std::size_t i = 0; i + 1 < LatencyHistogram::kBucketCount; ++i) {
    const std::uint64_t edge = LatencyHistogram::bucket_upper_edge(i);
    ASSERT_EQ(LatencyHistogram::bucket_of(edge), i) << i;
    ASSERT_EQ(LatencyHistogram::bucket_of(edge + 1), i + 1) << i;
  }
  EXPECT_EQ(LatencyHistogram::bucket_of(UINT64_MAX), LatencyHistogram::kBucketCount - 1);
  EXPECT_EQ(LatencyHistogram::bucket_upper_edge(LatencyHistogram::kBucketCount - 1), UINT64_MAX);
}

TEST(LatencyHistogram, BucketWidthIsAtMostOneThirtySecondOfItsValues) {
  for (std::size_t i = 64; i + 1 < LatencyHistogram::kBucketCount; ++i) {
    const std::uint64_t lower = LatencyHistogram::bucket_upper_edge(i - 1) + 1;
    const std::uint64_t upper = LatencyHistogram::bucket_upper_edge(i);
    ASSERT_LE(static_cast<double>(upper - lower + 1), static_cast<double>(lower) / 32.0) << i;
  }
}

TEST(LatencyHistogram, PercentilesBracketTheExactOrderStatistics) {
  std::mt19937_64 random(42);
  std::lognormal_distribution<double> latency(std::log(20'000.0), 0.8);  // ~20 us, long tail
  std::vector<std::uint64_t> values;
  const auto h = std::make_unique<LatencyHistogram>();
  for (int i = 0; i < 100'000; ++i) {
    const auto v = static_cast<std::uint64_t>(latency(random));
    values.push_back(v);
    h->record(v);
  }
  std::sort(values.begin(), values.end());
  EXPECT_EQ(h->count(), values.size());
  EXPECT_EQ(h->min(), values.front());
  EXPECT_EQ(h->max(), values.back());
  for (const double p : {0.5, 0.9, 0.99, 0.999}) {
    const auto rank = static_cast<std::size_t>(std::ceil(p * static_cast<double>(values.size())));
    const std::uint64_t exact = values[rank - 1];
    const std::uint64_t reported = h->percentile(p);
    EXPECT_GE(reported, exact) << p;
    EXPECT_LE(static_cast<double>(reported), static_cast<double>(exact) * (1.0 + 1.0 / 32.0)) << p;
  }
  EXPECT_EQ(h->percentile(1.0), values.back());
}

TEST(LatencyHistogram, ValuesBeyondTheRangeShareTheLastBucketAndReadTheMaximum) {
  constexpr unsigned kBits = LatencyHistogram::kRangeBits;
  const std::uint64_t beyond = kBits < 64 ? (std::uint64_t{1} << kBits) + 12'345 : UINT64_MAX;
  EXPECT_EQ(LatencyHistogram::bucket_of(beyond), LatencyHistogram::kBucketCount - 1);
  const auto h = std::make_unique<LatencyHistogram>();
  h->record(1'000);
  h->record(beyond);
  EXPECT_EQ(h->max(), beyond);
  EXPECT_EQ(h->percentile(1.0), beyond);
  EXPECT_EQ(h->percentile(0.5),
            LatencyHistogram::bucket_upper_edge(LatencyHistogram::bucket_of(1'000)));
}

TEST(LatencyHistogram, RecordAndPercentileDoNotAllocate) {
  const auto h = std::make_unique<LatencyHistogram>();
  test::AllocationScope scope;
  for (std::uint64_t v = 0; v < 10'000; ++v) h->record(v * 997);
  const std::uint64_t p99 = h->percentile(0.99);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(p99, 0u);
}

TEST(LatencyHistogram, ResetForgetsEverything) {
  const auto h = std::make_unique<LatencyHistogram>();
  h->record(5000);
  h->reset();
  EXPECT_EQ(h->count(), 0u);
  EXPECT_EQ(h->max(), 0u);
  h->record(7);
  EXPECT_EQ(h->min(), 7u);
  EXPECT_EQ(h->percentile(0.5), 7u);
}

}  // namespace
}  // namespace stiffis::cycle
