#pragma once
// Arm semihosting on a Cortex-M: text to the debugger's (here QEMU's) console and the exit
// status back to it. Each call is a BKPT 0xAB trap: with no debugger or emulator attached it
// stops the core (a HardFault on a real board without a probe), so a production image must not
// call these.
//
// Cost: one trap per call, the host's time. Memory: none. Errors: none reported (the host may
// drop output). Re-entrancy: call from one context at a time (the host sees one stream).

namespace stiffis::mcu {

/// Write the NUL-terminated `text` to the host console (SYS_WRITE0).
void semihost_write(const char* text);

/// Stop the program and report `status` as the emulator's exit code (SYS_EXIT_EXTENDED with
/// ADP_Stopped_ApplicationExit; QEMU exits with `status`).
[[noreturn]] void semihost_exit(int status);

}  // namespace stiffis::mcu
