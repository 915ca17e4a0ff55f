#include "sim/latency_stats.h"

#include <gtest/gtest.h>

#include "sim/periodic_clock.h"

namespace stiffis::hostsim {
namespace {

TEST(LatencyStats, NearestRankPercentiles) {
  LatencyStats s;
  EXPECT_EQ(s.percentile_ns(50), 0);
  EXPECT_EQ(s.max_ns(), 0);
  for (int v = 100; v >= 1; --v) s.add(v * 1000);  // 1..100 us, unsorted
  EXPECT_EQ(s.count(), 100u);
  EXPECT_EQ(s.percentile_ns(50), 50'000);
  EXPECT_EQ(s.percentile_ns(99), 99'000);
  EXPECT_EQ(s.percentile_ns(100), 100'000);
  EXPECT_EQ(s.max_ns(), 100'000);
  s.add(7);
  EXPECT_EQ(s.percentile_ns(0.5), 7);
}

// The clock's schedule is absolute: after N waits, at least N periods have elapsed (never less,
// which a relative sleep could not promise either, but a relative sleep would drift by the
// accumulated wake-up latency, which the lateness values show is not added to the schedule).
TEST(PeriodicClock, KeepsAnAbsoluteSchedule) {
  const std::int64_t period = 1'000'000;
  const std::int64_t start = monotonic_ns();
  PeriodicClock clock(period);
  std::int64_t total_late = 0;
  for (int i = 0; i < 20; ++i) total_late += clock.wait();
  const std::int64_t elapsed = monotonic_ns() - start;
  EXPECT_GE(elapsed, 20 * period);
  EXPECT_GE(total_late, 0);
  // restart() re-bases: the next wait is one period from now, not in the past.
  sleep_for_ns(5 * period);
  clock.restart();
  const std::int64_t before = monotonic_ns();
  clock.wait();
  EXPECT_GE(monotonic_ns() - before, period - 1000);
}

}  // namespace
}  // namespace stiffis::hostsim
