#pragma once
// SocketCAN stamps received frames with CLOCK_REALTIME; the node runs on CLOCK_MONOTONIC. This
// maps one to the other for the firmware's receive thread. Cost and memory per function below;
// no heap; one thread owns a KernelTimeMapper.

#include <cstdint>

#include "loop/linux_clock.h"

namespace stiffis::firmware {

/// The clocks KernelTimeMapper reads. The defaults are the system's; a test passes its own to
/// step the realtime clock, which it cannot do to the system's without privileges.
struct ClockReaders {
  std::int64_t (*monotonic)() = &monotonic_ns;  ///< CLOCK_MONOTONIC, ns
  std::int64_t (*realtime)() = &realtime_ns;    ///< CLOCK_REALTIME, ns
};

/// CLOCK_REALTIME minus CLOCK_MONOTONIC, estimated from `pairs` back-to-back reads
/// (monotonic, realtime, monotonic): the narrowest bracket wins, so a thread preempted during
/// one read pair does not shift the estimate. `bracket_ns` receives that bracket's width (the
/// estimate's uncertainty). Cost: 3 * pairs clock reads (vDSO); no heap.
[[nodiscard]] std::int64_t realtime_offset_ns(int pairs, std::int64_t& bracket_ns,
                                              const ClockReaders& clocks = {});

/// Maps SocketCAN kernel receive timestamps (CLOCK_REALTIME) to CLOCK_MONOTONIC with ONE offset
/// that changes only when the realtime clock is stepped. The sample assembler's spans and
/// silences are then exact kernel-timestamp differences, the same view as any other listener
/// on the bus (the host simulator's mirror); re-reading the offset per wake-up instead let a
/// preemption between the two clock reads move frames by milliseconds.
class KernelTimeMapper {
 public:
  KernelTimeMapper() = default;
  explicit KernelTimeMapper(const ClockReaders& clocks) : clocks_(clocks) {}
  /// Estimate the offset now (start-up of the thread that owns the mapper).
  void calibrate();
  /// Call once per wake-up (cheap: re-estimates at most every kRecheckNs and adopts a new
  /// offset only when it is well measured and differs by more than kStepNs: a clock step).
  void recheck(std::int64_t now_monotonic_ns);
  /// CLOCK_MONOTONIC ns of a kernel timestamp.
  [[nodiscard]] std::int64_t to_monotonic(std::int64_t kernel_realtime_ns) const {
    return kernel_realtime_ns - offset_ns_;
  }
  /// The offset in use (CLOCK_REALTIME - CLOCK_MONOTONIC, ns).
  [[nodiscard]] std::int64_t offset_ns() const { return offset_ns_; }
  /// Offsets adopted after the first (realtime clock steps seen).
  [[nodiscard]] std::uint64_t steps() const { return steps_; }

  static constexpr std::int64_t kRecheckNs = 1'000'000'000;  ///< re-estimate period
  static constexpr std::int64_t kStepNs = 1'000'000;         ///< change treated as a step
  static constexpr std::int64_t kMaxBracketNs = 100'000;     ///< trusted estimate's width

 private:
  ClockReaders clocks_{};
  std::int64_t offset_ns_ = 0;
  std::int64_t checked_ns_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace stiffis::firmware
