#include "stack_paint.h"

#include <cstdint>

extern "C" {
extern std::uint32_t __stack_limit__[];  // lowest word of the stack region (linker script)
extern std::uint32_t __stack_top__[];    // one past its highest word: the initial SP
}

namespace stiffis::mcu {
namespace {

constexpr std::uint32_t kPaint = 0xC5AC5AC5u;
// Words left unpainted below the current SP: the painting loop's own frame and any interrupt
// frame stacked meanwhile (8 words, 26 with the FPU's lazy context) must not be overwritten.
constexpr std::size_t kMarginWords = 32;

}  // namespace

void paint_stack() {
  std::uint32_t* sp = nullptr;
  asm volatile("mov %0, sp" : "=r"(sp));
  volatile std::uint32_t* word = __stack_limit__;
  std::uint32_t* const end = sp - kMarginWords;
  while (word < end) *word++ = kPaint;
}

std::size_t stack_high_water_bytes() {
  const volatile std::uint32_t* word = __stack_limit__;
  while (word < __stack_top__ && *word == kPaint) ++word;
  return static_cast<std::size_t>(__stack_top__ - word) * sizeof(std::uint32_t);
}

std::size_t stack_size_bytes() {
  return static_cast<std::size_t>(__stack_top__ - __stack_limit__) * sizeof(std::uint32_t);
}

}  // namespace stiffis::mcu
