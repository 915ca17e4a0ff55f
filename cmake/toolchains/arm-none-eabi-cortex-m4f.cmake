# Bare-metal Cortex-M4F (ARMv7E-M, single-precision FPU, hard-float ABI): Debian's
# gcc-arm-none-eabi with newlib-nano, for the core libraries and the test image under
# qemu-system-arm -M mps2-an386. `cmake --preset mcu-m4f` (float) or `mcu-m4f-double`.
#
# CMAKE_SYSTEM_NAME Generic makes the top-level CMakeLists.txt build only the core and the
# firmware/mcu + tests/mcu targets: no GoogleTest, no host programs, no install rules.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m4)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No host linker run at configure time: there is no board to run a test program on.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# The issue's target flags. -ffunction-sections/-fdata-sections with --gc-sections keep only
# what the image reaches (the readers of both rule formats, the writers, the planner's path DP
# are in the archives but not in an image that never calls them).
set(STIFFIS_MCU_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
set(CMAKE_C_FLAGS_INIT "${STIFFIS_MCU_CPU_FLAGS} -ffunction-sections -fdata-sections")
# -Wno-psabi: GCC notes every call that passes a std::initializer_list by value because its
# Arm ABI changed in GCC 7.1, which matters only when linking objects of an older GCC; an image is
# built by one compiler.
set(CMAKE_CXX_FLAGS_INIT
    "${STIFFIS_MCU_CPU_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -Wno-psabi")
set(CMAKE_ASM_FLAGS_INIT "${STIFFIS_MCU_CPU_FLAGS}")
# newlib-nano (--specs=nano.specs): the small libc, whose printf has no float support unless
# _printf_float is asked for, which nothing here does.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs -Wl,--gc-sections")

# Eigen is header-only and architecture-independent: the host's copy serves the target.
set(Eigen3_DIR /usr/share/eigen3/cmake)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
