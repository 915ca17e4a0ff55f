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

#include <cstdint>
#include <cstdio>
#include <string>

#include "cycle/latency_histogram.h"
#include "loop/receive_cycle.h"
#include "loop/supervisor.h"
#include "transport/can_socket.h"

namespace stiffis::firmware {

/// Everything the summary reports (references to the stopped threads' state).
struct SummaryInputs {
  std::string reason;                                       ///< e.g. "stopped by SIGTERM"
  double run_seconds = 0;                                   ///< wall time from start to stop
  const ReceiveCycle* receive = nullptr;                    ///< the receive cycle
  const Supervisor* supervisor = nullptr;                   ///< the supervision tick
  const transport::TransportCounters* rx_socket = nullptr;  ///< RX (and RESULT/INDICES TX) socket
  const transport::TransportCounters* tx_socket = nullptr;  ///< STATUS socket
  std::uint64_t reloads_accepted = 0;                       ///< SIGHUP reloads published
  std::uint64_t reloads_rejected = 0;                       ///< SIGHUP reloads refused
  std::uint64_t log_lines_dropped = 0;  ///< real-time log lines lost (ring full)
};

/// Write the summary to `out`.
void write_summary(const SummaryInputs& in, std::FILE* out);

}  // namespace stiffis::firmware
