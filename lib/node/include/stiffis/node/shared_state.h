#pragma once
// What the receive cycle, the supervision and the driver around them share: lock-free atomics
// only (no mutex anywhere near the cycle). The receive cycle publishes a snapshot of its last
// answer as one 64-bit word so that STATUS never mixes fields of two different samples.
//
// Cost: every member is O(1), one atomic operation. Memory: a plain object, caller-owned (one
// per node), no heap. Thread-safety: any thread may call raise() and read the members; the
// writers are documented per member. A target whose 64-bit atomics are not lock-free cannot use
// it as is (the static_asserts below say so at compile time), unless it is single-core and says
// how it makes them indivisible (STIFFIS_NODE_ATOMICS_BY_IRQ_MASK, below).

#include <atomic>
#include <cstdint>

#include <stiffis/canproto/messages.h>

namespace stiffis::node {

/// The last answered sample as the supervision thread sees it (packed into one atomic word).
struct CycleSnapshot {
  canproto::State state = canproto::State::kOk;  ///< of the last sample
  canproto::StabilityClass stability_class = canproto::StabilityClass::kLess;  ///< of it
  std::uint8_t sequence = 0;          ///< its sequence counter
  std::uint32_t compute_time_ns = 0;  ///< its compute time (saturated to 32 bits)
  bool valid = false;                 ///< false until the first sample

  [[nodiscard]] std::uint64_t pack() const {
    return static_cast<std::uint64_t>(static_cast<std::uint8_t>(state)) |
           static_cast<std::uint64_t>(static_cast<std::uint8_t>(stability_class)) << 8 |
           static_cast<std::uint64_t>(sequence) << 16 |
           static_cast<std::uint64_t>(valid ? 1 : 0) << 24 |
           static_cast<std::uint64_t>(compute_time_ns) << 32;
  }
  [[nodiscard]] static CycleSnapshot unpack(std::uint64_t word) {
    CycleSnapshot s;
    s.state = static_cast<canproto::State>(word & 0xFF);
    s.stability_class = static_cast<canproto::StabilityClass>((word >> 8) & 0xFF);
    s.sequence = static_cast<std::uint8_t>((word >> 16) & 0xFF);
    s.valid = ((word >> 24) & 0xFF) != 0;
    s.compute_time_ns = static_cast<std::uint32_t>(word >> 32);
    return s;
  }
};

struct SharedState {
  std::atomic<std::uint64_t> snapshot{0};  ///< CycleSnapshot::pack() of the last sample
  /// Node clock time (ns) of the last complete joint sample; start time until the first.
  /// Written by the receive cycle (and the driver at start-up), read by the supervision.
  std::atomic<std::int64_t> last_sample_ns{0};
  /// canproto::StatusFlag bits raised since the last STATUS (OR-ed in, taken by exchange).
  std::atomic<std::uint8_t> pending_flags{0};
  std::atomic<bool> stop{false};  ///< set by the driver's main thread; loops leave when set

  /// Raise STATUS flag bits for the next STATUS (any thread).
  void raise(std::uint8_t flags) { pending_flags.fetch_or(flags, std::memory_order_relaxed); }
};

// A single-core target without 64-bit lock-free atomics (a Cortex-M: no LDREXD) defines
// STIFFIS_NODE_ATOMICS_BY_IRQ_MASK and provides the 8-byte __atomic_* functions with interrupts
// masked, which makes them indivisible for every context of that core (firmware/mcu does).
#ifndef STIFFIS_NODE_ATOMICS_BY_IRQ_MASK
static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "snapshot must be lock-free");
static_assert(std::atomic<std::int64_t>::is_always_lock_free, "timestamps must be lock-free");
#endif

}  // namespace stiffis::node
