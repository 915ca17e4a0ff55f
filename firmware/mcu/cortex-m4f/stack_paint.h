#pragma once
// Stack high-water mark by painting: before main() the reset handler fills the unused stack
// with a pattern; the deepest word no longer holding it marks the most stack ever used. The
// figure is a lower bound of the true peak only if something wrote every word it reserved (a
// frame that reserves but never writes a word is not seen), which is why the report calls it
// a high-water mark, not a peak.
//
// Cost: paint_stack() and stack_high_water_bytes() are linear in the stack size. Memory: none.
// Re-entrancy: call from the main context.

#include <cstddef>

namespace stiffis::mcu {

/// Fill the stack below the caller's frame (less a small margin) with the pattern. Called once
/// by the reset handler, before static constructors and main().
void paint_stack();

/// Bytes of the stack region used so far: from its top down to the deepest overwritten word.
[[nodiscard]] std::size_t stack_high_water_bytes();

/// Size of the stack region the linker script reserves (STACK_SIZE), bytes.
[[nodiscard]] std::size_t stack_size_bytes();

}  // namespace stiffis::mcu
