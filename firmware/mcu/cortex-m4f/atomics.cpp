// The 8-byte atomic operations that GCC calls out of line on ARMv7E-M (which has LDREX/STREX
// for up to 4 bytes, and no LDREXD): made indivisible by masking interrupts (PRIMASK) around
// them. Only load and store: node::SharedState uses no other 8-byte operation, and one it
// started to use would fail the link (an undefined __atomic_*_8), not run untested code. Correct on
// a single core, which is what STIFFIS_NODE_ATOMICS_BY_IRQ_MASK promises node::SharedState; a
// multi-core part needs a hardware spinlock instead. The memory-order argument is ignored: with
// interrupts masked the access is sequentially consistent on one core.
#include <cstdint>

namespace {

// Saves PRIMASK and masks interrupts; restores the saved state when it goes out of scope.
class InterruptMask {
 public:
  InterruptMask() { asm volatile("mrs %0, primask\n cpsid i" : "=r"(saved_)::"memory"); }
  ~InterruptMask() { asm volatile("msr primask, %0" ::"r"(saved_) : "memory"); }
  InterruptMask(const InterruptMask&) = delete;
  InterruptMask& operator=(const InterruptMask&) = delete;

 private:
  std::uint32_t saved_ = 0;
};

}  // namespace

extern "C" {

std::uint64_t __atomic_load_8(const volatile void* address, int) {
  const InterruptMask mask;
  return *static_cast<const volatile std::uint64_t*>(address);
}

void __atomic_store_8(volatile void* address, std::uint64_t value, int) {
  const InterruptMask mask;
  *static_cast<volatile std::uint64_t*>(address) = value;
}

}  // extern "C"
