#pragma once
// The end-of-run summary: one `name value...` line per counter, aligned for people and trivially
// split on whitespace by scripts (the tests and the host simulator read it). Format:
//
//   # stiffis-firmware summary: stopped by SIGTERM after 12.345 s
//   cycles                      6172
//   ...
//   compute_time_ns             p50 2100 p99 3500 max 12000 count 6172
//
// Every counter is listed even when zero, so a missing line is a bug, never "nothing happened".
// The same statistics also go out while the firmware runs: the whole summary on SIGUSR1, and one
// compact line at the config's stats_interval_s (write_stats_line).

#include <cstdint>
#include <cstdio>
#include <string>

#include "loop/firmware_stats.h"

namespace stiffis::firmware {

/// Everything the summary reports.
struct SummaryInputs {
  std::string reason;                     ///< e.g. "stopped by SIGTERM", "running (SIGUSR1)"
  double run_seconds = 0;                 ///< wall time from start to now
  const ReceiveStats* receive = nullptr;  ///< the receive thread's statistics
  const SupervisionStats* supervision = nullptr;  ///< the supervision thread's statistics
  std::uint64_t reloads_accepted = 0;             ///< SIGHUP reloads published
  std::uint64_t reloads_rejected = 0;             ///< SIGHUP reloads refused
  std::uint64_t log_lines_dropped = 0;            ///< real-time log lines lost (ring full)
};

/// Write the summary to `out` and flush it; false when the stream reports a write error.
bool write_summary(const SummaryInputs& in, std::FILE* out);

/// One line for a log that is read while the firmware runs (the journal under systemd):
///   stiffis-firmware: stats: up 60.0 s, cycles 30000, results 30000, not_published 0, ...
/// the counters an operator watches, each as `name value`; flushed; false on a write error.
bool write_stats_line(const SummaryInputs& in, std::FILE* out);

}  // namespace stiffis::firmware
