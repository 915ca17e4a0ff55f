#include "loop/log_ring.h"

#include <cstdarg>

namespace stiffis::firmware {

bool LogRing::push(const char* format, ...) {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  const std::uint64_t tail = tail_.load(std::memory_order_acquire);
  if (head - tail >= kSlots) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  auto& line = lines_[head % kSlots];
  va_list args;
  va_start(args, format);
  std::vsnprintf(line.data(), line.size(), format, args);
  va_end(args);
  head_.store(head + 1, std::memory_order_release);
  return true;
}

std::size_t LogRing::drain(std::FILE* out) {
  std::size_t written = 0;
  std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  const std::uint64_t head = head_.load(std::memory_order_acquire);
  while (tail != head) {
    std::fprintf(out, "%s\n", lines_[tail % kSlots].data());
    ++tail;
    ++written;
    tail_.store(tail, std::memory_order_release);
  }
  return written;
}

}  // namespace stiffis::firmware
