#pragma once
// A fixed-rate release clock: absolute deadlines on CLOCK_MONOTONIC, slept to with
// clock_nanosleep(TIMER_ABSTIME), so jitter never accumulates into drift. A late wake-up is
// counted and the schedule is kept (the next deadline is not pushed back), except after a
// deliberate pause (`skip`), which re-bases the schedule.

#include <cstdint>
#include <ctime>

#include "loop/linux_clock.h"

namespace stiffis::hostsim {

using firmware::monotonic_ns;  // one CLOCK_MONOTONIC reader for the firmware and the simulator

class PeriodicClock {
 public:
  /// `period_ns` > 0. The first deadline is one period after construction.
  explicit PeriodicClock(std::int64_t period_ns);
  /// Sleep until the next deadline (returns at once if it has passed); returns the lateness of
  /// the wake-up in ns (>= 0). A wake-up later than one full period counts as an overrun.
  std::int64_t wait();
  /// Re-base the schedule to start one period from now (after a stall or a burst).
  void restart();
  /// Deadlines that were missed by more than one period.
  [[nodiscard]] std::uint64_t overruns() const { return overruns_; }
  /// The period, ns.
  [[nodiscard]] std::int64_t period_ns() const { return period_ns_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_;
  std::uint64_t overruns_ = 0;
};

/// Sleep for `duration_ns` on CLOCK_MONOTONIC (absolute deadline; restarts after signals).
void sleep_for_ns(std::int64_t duration_ns);

}  // namespace stiffis::hostsim
