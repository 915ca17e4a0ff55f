#pragma once
// Hands a copy of a real-time thread's statistics to the main thread while both run, without a
// lock and without the real-time thread ever waiting: the main thread asks, the owner copies at
// its next wake-up, the main thread reads the copy and gives the slot back.
//
//   main thread                          owner (real-time) thread, once per wake-up
//   if (h.request()) ...asked...         h.serve([&](Stats& s) { s = ...its counters...; });
//   if (const Stats* s = h.ready()) { ...format *s...; h.release(); }
//
// Why it cannot tear: the owner writes the copy only between seeing kRequested and publishing
// kReady (release), and the main thread reads it only between seeing kReady (acquire) and
// storing kIdle; neither touches the copy outside its own window. One requester, one owner.
// Cost for the owner: one relaxed load per wake-up; one copy of Stats (and a release store) per
// request. No heap, no syscalls.

#include <atomic>
#include <cstdint>

namespace stiffis::firmware {

template <typename Stats>
class StatsHandoff {
 public:
  // --- requester (main thread) ---
  /// Ask the owner for a copy; false when a request is already outstanding or not released.
  bool request() {
    std::uint8_t idle = kIdle;
    return state_.compare_exchange_strong(idle, kRequested, std::memory_order_relaxed);
  }
  /// The copy, once the owner has made it; nullptr until then.
  [[nodiscard]] const Stats* ready() const {
    return state_.load(std::memory_order_acquire) == kReady ? &copy_ : nullptr;
  }
  /// Done reading the copy: the next request() may be made.
  void release() { state_.store(kIdle, std::memory_order_release); }

  // --- owner (the thread whose statistics these are) ---
  /// When a copy was asked for, fill it with `fill(Stats&)` and publish it.
  template <typename Fill>
  void serve(Fill&& fill) {
    if (state_.load(std::memory_order_acquire) != kRequested) return;
    fill(copy_);
    state_.store(kReady, std::memory_order_release);
  }

 private:
  static constexpr std::uint8_t kIdle = 0;
  static constexpr std::uint8_t kRequested = 1;
  static constexpr std::uint8_t kReady = 2;
  std::atomic<std::uint8_t> state_{kIdle};
  Stats copy_{};
};

}  // namespace stiffis::firmware
