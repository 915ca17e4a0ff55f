#include "mps2_counter.h"

namespace stiffis::mcu {
namespace {

constexpr std::uintptr_t kFpgaioCounter = 0x40028018;
constexpr std::int64_t kNsPerTick = 1'000'000'000 / kCounterHz;
static_assert(1'000'000'000 % kCounterHz == 0, "a whole number of ns per tick");

std::uint32_t last_ticks = 0;
std::uint64_t wraps = 0;

}  // namespace

std::uint32_t counter_ticks() {
  return *reinterpret_cast<volatile std::uint32_t*>(kFpgaioCounter);
}

std::int64_t counter_ns() {
  const std::uint32_t now = counter_ticks();
  if (now < last_ticks) ++wraps;
  last_ticks = now;
  const std::uint64_t ticks = (wraps << 32) | now;
  return static_cast<std::int64_t>(ticks) * kNsPerTick;
}

}  // namespace stiffis::mcu
