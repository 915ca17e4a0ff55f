#pragma once
// The node's clock, passed in: the core reads no OS clock. The firmware implements it with
// CLOCK_MONOTONIC, a microcontroller port with its cycle counter, a test with a fake.
//
// Contract for implementations: monotonic (never steps backwards), nanoseconds since any fixed
// origin, O(1), no heap, no blocking; safe to call from the thread that owns the node object
// using it (the node never calls it from two threads at once).

#include <cstdint>

namespace stiffis::node {

class Clock {
 public:
  virtual ~Clock() = default;
  /// Now, in ns on a monotonic clock.
  [[nodiscard]] virtual std::int64_t now_ns() = 0;
};

}  // namespace stiffis::node
