# 64-bit ARM Linux (Debian arm64), e.g. a Cortex-A53/A72 controller board: Debian's
# g++-aarch64-linux-gnu, tested under qemu-aarch64. `cmake --preset cross-aarch64`.
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(STIFFIS_CROSS_TRIPLET aarch64-linux-gnu)
set(STIFFIS_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)
