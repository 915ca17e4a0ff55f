# 32-bit ARM Linux with hardware float (Debian armhf: ARMv7-A, VFPv3-D16, Thumb-2), e.g. a
# Cortex-A7/A9 board: Debian's g++-arm-linux-gnueabihf, tested under qemu-arm.
# `cmake --preset cross-armhf`.
set(CMAKE_SYSTEM_PROCESSOR armv7l)
set(STIFFIS_CROSS_TRIPLET arm-linux-gnueabihf)
set(STIFFIS_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
