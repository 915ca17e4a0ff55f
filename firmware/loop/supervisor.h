#pragma once
// The supervision tick: every period, one STATUS frame with the state of the last answered
// sample (or "stale input" when no complete sample arrived within the stale timeout), its
// stability class and compute time, and the flags raised since the previous STATUS that went
// out (a refused STATUS hands its flags on, so an event during an outage is still reported). The
// thread around it sleeps with clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME) on an absolute grid
// so the period does not drift; a tick that wakes after the next grid point has passed counts the
// missed periods and raises "deadline overrun".
//
// Cost per tick: two atomic loads, one exchange, one encode, one send. No heap, no locks.

#include <cstdint>

#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/latency_histogram.h>
#include "loop/receive_cycle.h"
#include "loop/shared_state.h"

namespace stiffis::firmware {

/// Set-up of a Supervisor (copied).
struct SupervisorSetup {
  canproto::ProtocolConfig protocol{};         ///< output IDs
  std::int64_t period_ns = 2'000'000;          ///< STATUS period
  std::int64_t stale_timeout_ns = 10'000'000;  ///< no complete sample for this long: stale
};

/// Counters of the supervision thread.
struct SupervisorCounters {
  std::uint64_t ticks = 0;           ///< tick() calls
  std::uint64_t status_sent = 0;     ///< STATUS frames queued
  std::uint64_t status_dropped = 0;  ///< STATUS frames the sink refused
  std::uint64_t missed_periods = 0;  ///< grid points skipped because a tick woke too late
  /// Entries into "stale input": the start (no sample yet), then every fresh -> stale change.
  std::uint64_t stale_events = 0;
  std::uint64_t stale_ticks = 0;  ///< STATUS frames sent with state stale input
};

class Supervisor {
 public:
  Supervisor(const SupervisorSetup& setup, SharedState& shared);

  /// One tick scheduled for `scheduled_ns` and running at `now_ns` (both CLOCK_MONOTONIC):
  /// build STATUS and hand it to `sink`. Returns the STATUS sent.
  canproto::StatusMessage tick(std::int64_t scheduled_ns, std::int64_t now_ns, FrameSink& sink);

  /// The next grid point after a tick scheduled at `scheduled_ns` that ran until `now_ns`;
  /// skips (and counts) grid points already past and raises "deadline overrun" for them.
  std::int64_t next_deadline(std::int64_t scheduled_ns, std::int64_t now_ns);

  [[nodiscard]] const SupervisorCounters& counters() const { return counters_; }  ///< counters
  /// clock_nanosleep wake-up latency: actual wake-up minus the scheduled time (ns).
  [[nodiscard]] const cycle::LatencyHistogram& wake_latency() const { return wake_ns_; }

 private:
  SupervisorSetup setup_;
  SharedState& shared_;
  SupervisorCounters counters_;
  cycle::LatencyHistogram wake_ns_;
  bool was_stale_ = false;  // so that the stale start (no sample yet) is the first event
};

}  // namespace stiffis::firmware
