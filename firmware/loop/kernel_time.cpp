#include "loop/kernel_time.h"

namespace stiffis::firmware {

std::int64_t realtime_offset_ns(int pairs, std::int64_t& bracket_ns, const ClockReaders& clocks) {
  std::int64_t best_offset = 0;
  std::int64_t best_width = -1;
  for (int i = 0; i < pairs; ++i) {
    const std::int64_t before = clocks.monotonic();
    const std::int64_t real = clocks.realtime();
    const std::int64_t after = clocks.monotonic();
    const std::int64_t width = after - before;
    if (best_width < 0 || width < best_width) {
      best_width = width;
      best_offset = real - (before + width / 2);
    }
  }
  bracket_ns = best_width < 0 ? 0 : best_width;
  return best_offset;
}

void KernelTimeMapper::calibrate() {
  std::int64_t bracket_ns = 0;
  offset_ns_ = realtime_offset_ns(16, bracket_ns, clocks_);
  checked_ns_ = clocks_.monotonic();
}

void KernelTimeMapper::recheck(std::int64_t now_monotonic_ns) {
  if (now_monotonic_ns - checked_ns_ < kRecheckNs) return;
  checked_ns_ = now_monotonic_ns;
  std::int64_t bracket_ns = 0;
  const std::int64_t offset = realtime_offset_ns(4, bracket_ns, clocks_);
  if (bracket_ns > kMaxBracketNs) return;  // preempted in every pair: try again next time
  const std::int64_t change = offset > offset_ns_ ? offset - offset_ns_ : offset_ns_ - offset;
  if (change > kStepNs) {
    offset_ns_ = offset;
    ++steps_;
  }
}

}  // namespace stiffis::firmware
