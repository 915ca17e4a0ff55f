#include "semihosting.h"

#include <cstdint>

namespace stiffis::mcu {
namespace {

constexpr std::uint32_t kSysWrite0 = 0x04;
constexpr std::uint32_t kSysExitExtended = 0x20;
// The reason code of a normal exit: with SYS_EXIT_EXTENDED its second word is the exit code
// (plain SYS_EXIT on 32-bit Arm carries no code, only "success" or not).
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

std::uint32_t semihost_call(std::uint32_t operation, const void* argument) {
  register std::uint32_t r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void semihost_write(const char* text) {
  (void)semihost_call(kSysWrite0, text);
}

void semihost_exit(int status) {
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  (void)semihost_call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace stiffis::mcu
