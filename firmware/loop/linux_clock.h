#pragma once
// The Linux clocks, in one place for the firmware and the host simulator: CLOCK_MONOTONIC and
// CLOCK_REALTIME as ns, the conversion for clock_nanosleep, and the node::Clock the receive
// cycle reads. Each read is one clock_gettime (vDSO: no syscall); no heap; thread-safe.

#include <time.h>

#include <cstdint>

#include <stiffis/node/clock.h>

namespace stiffis::firmware {

/// CLOCK_MONOTONIC now, ns.
[[nodiscard]] std::int64_t monotonic_ns();
/// CLOCK_REALTIME now, ns (the clock of SocketCAN's kernel timestamps).
[[nodiscard]] std::int64_t realtime_ns();
/// `ns` (>= 0) as a timespec, for clock_nanosleep(..., TIMER_ABSTIME, ...).
[[nodiscard]] timespec to_timespec(std::int64_t ns);

/// The node's clock on Linux: CLOCK_MONOTONIC.
class MonotonicClock final : public node::Clock {
 public:
  [[nodiscard]] std::int64_t now_ns() override { return monotonic_ns(); }
};

}  // namespace stiffis::firmware
