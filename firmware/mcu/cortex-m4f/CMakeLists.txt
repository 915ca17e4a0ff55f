# Board support for a Cortex-M4F on the Arm MPS2 AN386 FPGA image (qemu-system-arm -M
# mps2-an386): vector table and reset, the linker script of its memory map, semihosting output
# and exit, stack painting, the newlib stubs (no heap), the 8-byte atomics of one core, and the
# board's free-running counter as a clock. An OBJECT library, so that every part (the vector
# table above all, which nothing references) is linked into each image.
add_library(stiffis_mcu_board OBJECT
  startup.cpp
  semihosting.cpp
  stack_paint.cpp
  heap_guard.cpp
  syscalls.cpp
  atomics.cpp
  mps2_counter.cpp
)
target_include_directories(stiffis_mcu_board PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stiffis_mcu_board PRIVATE stiffis_core_flags)
set(STIFFIS_MCU_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld
    CACHE INTERNAL "linker script of the mcu images")

# stiffis_add_mcu_image(NAME SOURCES...): a bare-metal executable NAME.elf with the board
# support, the AN386 linker script and a map file beside it.
function(stiffis_add_mcu_image name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_link_libraries(${name} PRIVATE stiffis_mcu_board stiffis_core_flags)
  # -nostartfiles: the reset handler (startup.cpp) is the entry, not newlib's crt0.
  target_link_options(${name} PRIVATE -nostartfiles -T${STIFFIS_MCU_LINKER_SCRIPT}
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${STIFFIS_MCU_LINKER_SCRIPT})
endfunction()
