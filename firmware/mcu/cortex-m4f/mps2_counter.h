#pragma once
// The MPS2 FPGAIO free-running counter (COUNTER, 0x40028018): 32 bits, counting the board's
// 25 MHz prescaler clock with PRESCALE = 0 (the reset value). Under qemu-system-arm it runs on
// QEMU's virtual clock, so with `-icount shift=0` (1 ns of virtual time per instruction) one
// tick is exactly 40 instructions: the image measures instruction counts with it.
//
// Cost: one peripheral read (counter_ticks) plus a little arithmetic. Memory: 12 bytes of
// state for the 64-bit extension. Re-entrancy: counter_ns() keeps state and must be called
// from one context only (the image's main loop).

#include <cstdint>

namespace stiffis::mcu {

/// Counter frequency, ticks per second.
inline constexpr std::uint32_t kCounterHz = 25'000'000;

/// The raw counter (wraps after 2^32 ticks, 171.8 s).
[[nodiscard]] std::uint32_t counter_ticks();

/// Monotonic time in ns since reset, the counter extended to 64 bits (call at least once per
/// wrap, i.e. every 171 s, so that no wrap is missed).
[[nodiscard]] std::int64_t counter_ns();

}  // namespace stiffis::mcu
