/* The Arm MPS2 AN386 FPGA image (Cortex-M4F) as qemu-system-arm -M mps2-an386 models it:
 * ZBT SSRAM1, 4 MiB at 0x00000000, holds the code (the board's "flash": the vector table must
 * sit at address 0, and QEMU loads the ELF there); ZBT SSRAM2/3, 4 MiB at 0x20000000, holds
 * data, bss and the stack. Peripherals used: FPGAIO at 0x40028000 (its free-running counter).
 * The regions are the board's; the image's own budget (64 KiB flash, 24 KiB RAM) is checked by
 * tests/mcu/report, not by the linker. */
MEMORY
{
  FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
  RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 4M
}

/* Room reserved for the stack above .bss; stack_paint.cpp measures how much of it was used. */
STACK_SIZE = 0x10000;

ENTRY(reset_handler)

SECTIONS
{
  .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
  .text : {
    *(.text .text.*)
    KEEP(*(.init)) KEEP(*(.fini))
  } > FLASH
  .rodata : {
    *(.rodata .rodata.*)
    . = ALIGN(4);
    __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
    __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
    __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
  } > FLASH
  .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > FLASH

  .data : ALIGN(4) {
    __data_start__ = .;
    *(.data .data.*)
    . = ALIGN(4);
    __data_end__ = .;
  } > RAM AT > FLASH
  __data_load__ = LOADADDR(.data);

  .bss (NOLOAD) : ALIGN(4) {
    __bss_start__ = .;
    *(.bss .bss.* COMMON)
    . = ALIGN(4);
    __bss_end__ = .;
  } > RAM

  .stack (NOLOAD) : ALIGN(8) {
    __stack_limit__ = .;
    . += STACK_SIZE;
    __stack_top__ = .;
  } > RAM
  /* newlib's sbrk would start here; _sbrk (syscalls.cpp) refuses every request instead. */
  end = .;
}
