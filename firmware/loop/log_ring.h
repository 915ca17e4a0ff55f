#pragma once
// Logging from real-time threads without touching stderr in the cycle: the thread formats a line
// into a fixed slot of a single-producer / single-consumer ring (no heap, no lock, no syscall),
// and a normal thread drains the ring to stderr. When the ring is full the line is dropped and
// counted, never waited for.

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>

#include <stiffis/node/log.h>

namespace stiffis::firmware {

class LogRing {
 public:
  static constexpr std::size_t kSlots = 64;        ///< lines buffered between drains
  static constexpr std::size_t kLineLength = 200;  ///< characters per line (longer are cut)

  /// Producer side (one thread): format a line; false (and counted) when the ring is full.
  bool push(const char* format, ...) __attribute__((format(printf, 2, 3)));

  /// Consumer side (one thread): write every queued line to `out` with a newline; returns the
  /// number written.
  std::size_t drain(std::FILE* out);

  /// Lines dropped because the ring was full.
  [[nodiscard]] std::uint64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  std::array<std::array<char, kLineLength>, kSlots> lines_{};
  std::atomic<std::uint64_t> head_{0};  // next slot the producer writes
  std::atomic<std::uint64_t> tail_{0};  // next slot the consumer reads
  std::atomic<std::uint64_t> dropped_{0};
};

/// A LogRing as the node's log: each line goes in as "PREFIX: line" (the program name), with
/// the ring's cost and its drop-when-full behaviour. Producer side: one thread.
class RingLog final : public node::Log {
 public:
  RingLog(LogRing& ring, const char* prefix) : ring_(ring), prefix_(prefix) {}
  void write(const char* line) override { (void)ring_.push("%s: %s", prefix_, line); }

 private:
  LogRing& ring_;
  const char* prefix_;
};

}  // namespace stiffis::firmware
