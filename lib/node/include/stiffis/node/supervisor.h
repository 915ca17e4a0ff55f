#pragma once
// The node's supervision state machine: every period, one STATUS frame with the state of the
// last answered sample (or "stale input" when no complete sample arrived within the stale
// timeout), its stability class and compute time, and the flags raised since the previous
// STATUS that went out (a refused STATUS hands its flags on, so an event during an outage is
// still reported). The driver around it sleeps on an absolute grid of its clock (the firmware:
// clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME)) so the period does not drift; a tick that
// wakes after the next grid point has passed counts the missed periods and raises "deadline
// overrun". Changes between stale and fresh input, and missed periods (at most one line per
// second), are written to the Log passed in.
//
// Units: times in ns on the node's clock (the one the receive cycle stamps samples with).
// Cost per tick: two atomic loads, one exchange, one encode, one send, at most one log line.
// Memory: no heap; a fixed-size object holding one latency histogram. No locks, no OS calls.
// Errors: a refused STATUS is counted and its flags carried over, never returned.
// Re-entrancy: one thread owns a Supervisor; it shares only SharedState with the receive cycle.

#include <cstdint>

#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/latency_histogram.h>
#include <stiffis/node/frame_sink.h>
#include <stiffis/node/log.h>
#include <stiffis/node/shared_state.h>

namespace stiffis::node {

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
  /// `shared` and `log` must outlive the supervisor.
  Supervisor(const SupervisorSetup& setup, SharedState& shared, Log& log);

  /// One tick scheduled for `scheduled_ns` and running at `now_ns`: build STATUS and hand it to
  /// `sink`; log a change between stale and fresh input. Returns the STATUS sent.
  canproto::StatusMessage tick(std::int64_t scheduled_ns, std::int64_t now_ns, FrameSink& sink);

  /// The next grid point after a tick scheduled at `scheduled_ns` that ran until `now_ns`;
  /// skips (and counts) grid points already past, raises "deadline overrun" for them and logs
  /// them (at most one line per second).
  std::int64_t next_deadline(std::int64_t scheduled_ns, std::int64_t now_ns);

  [[nodiscard]] const SupervisorCounters& counters() const { return counters_; }  ///< counters
  /// Wake-up latency: actual wake-up minus the scheduled time (ns).
  [[nodiscard]] const cycle::LatencyHistogram& wake_latency() const { return wake_ns_; }

 private:
  void log_input_change(bool stale);
  void log_missed_periods(std::int64_t now_ns);

  SupervisorSetup setup_;
  SharedState& shared_;
  Log& log_;
  SupervisorCounters counters_;
  cycle::LatencyHistogram wake_ns_;
  bool was_stale_ = false;  // so that the stale start (no sample yet) is the first event
  // The log reports changes only: the start is stale, and staying stale says nothing new.
  bool logged_stale_ = true;
  bool logged_fresh_ = false;          // until the first fresh input, a stale tick is no change
  std::uint64_t missed_logged_ = 0;    // missed_periods at the last line about them
  std::int64_t missed_logged_ns_ = 0;  // when that line was written
};

}  // namespace stiffis::node
