// Reset and exceptions of the Cortex-M4F image: the vector table at address 0, the reset
// handler (FPU on, .data copied, .bss zeroed, stack painted, constructors, main, exit with its
// status through semihosting) and fault handlers that report and fail the image.
#include <cstdint>

#include "semihosting.h"
#include "stack_paint.h"

extern "C" {
extern std::uint32_t __data_load__[];
extern std::uint32_t __data_start__[];
extern std::uint32_t __data_end__[];
extern std::uint32_t __bss_start__[];
extern std::uint32_t __bss_end__[];
extern std::uint32_t __stack_top__[];
void __libc_init_array();
// main() under another name: ISO C++ forbids a program to call main itself.
int application_main() asm("main");
[[noreturn]] void reset_handler();
[[noreturn]] void start_after_fpu();
}

namespace {

[[noreturn]] void fail(const char* what) {
  stiffis::mcu::semihost_write(what);
  stiffis::mcu::semihost_exit(3);
}

void nmi_handler() {
  fail("mcu: NMI\n");
}
void hard_fault_handler() {
  fail("mcu: HardFault\n");
}
void mem_manage_handler() {
  fail("mcu: MemManage fault\n");
}
void bus_fault_handler() {
  fail("mcu: BusFault\n");
}
void usage_fault_handler() {
  fail("mcu: UsageFault\n");
}
void unexpected_handler() {
  fail("mcu: unexpected exception or interrupt\n");
}

using Handler = void (*)();

// The ARMv7-M vector table: initial SP, then the 15 system exceptions (no peripheral interrupt
// is enabled, so none is listed: the VTOR table may end here).
struct VectorTable {
  const void* initial_sp;
  Handler handlers[15];
};

}  // namespace

[[gnu::section(".isr_vector"), gnu::used]] const VectorTable vector_table = {
    __stack_top__,
    {reset_handler, nmi_handler, hard_fault_handler, mem_manage_handler, bus_fault_handler,
     usage_fault_handler, nullptr, nullptr, nullptr, nullptr, unexpected_handler,
     unexpected_handler, nullptr, unexpected_handler, unexpected_handler}};

// The FPU is enabled (CPACR: CP10 and CP11 full access) in assembly, before any compiled code
// runs: with -mfloat-abi=hard the compiler may touch s-registers in any function, and doing so
// with the FPU off is a UsageFault (NOCP).
[[gnu::naked]] void reset_handler() {
  asm volatile(
      "ldr r0, =0xE000ED88\n"
      "ldr r1, [r0]\n"
      "orr r1, r1, #(0xF << 20)\n"
      "str r1, [r0]\n"
      "dsb\n"
      "isb\n"
      "b start_after_fpu\n");
}

// -nostartfiles leaves out crti/crtn, whose _init/_fini __libc_init_array calls: the
// constructors it runs are the .init_array ones, so these have nothing to do.
extern "C" void _init() {}
extern "C" void _fini() {}
// What crtbegin.o would define: the handle __cxa_atexit files a static object's destructor
// under (the image never returns from main to run them, but registering them needs it).
extern "C" {
void* __dso_handle = nullptr;
}

void start_after_fpu() {
  const volatile std::uint32_t* from = __data_load__;
  for (volatile std::uint32_t* to = __data_start__; to < __data_end__;) *to++ = *from++;
  for (volatile std::uint32_t* to = __bss_start__; to < __bss_end__;) *to++ = 0;
  stiffis::mcu::paint_stack();
  __libc_init_array();
  stiffis::mcu::semihost_exit(application_main());
}
