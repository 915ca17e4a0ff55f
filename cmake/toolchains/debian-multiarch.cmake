# The part the Debian cross toolchain files share; each sets STIFFIS_CROSS_TRIPLET (the GNU
# triplet, also Debian's multiarch directory) and STIFFIS_CROSS_QEMU (the qemu-user binary)
# first, then includes this.
#
# Compiler: Debian's cross g++ (g++-<triplet>). Target libraries (GoogleTest, fuzzylite, KDL,
# libpng) come from Debian's multiarch packages (<package>:arm64, :armhf; `.ci/deps cross`), in
# /usr/lib/<triplet>, where CMake looks by CMAKE_LIBRARY_ARCHITECTURE; headers and Eigen are
# architecture-independent and shared with the native build. Host tools (python3, bash, nm) are
# the host's.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_CXX_COMPILER ${STIFFIS_CROSS_TRIPLET}-g++)
set(CMAKE_LIBRARY_ARCHITECTURE ${STIFFIS_CROSS_TRIPLET})
# pkg-config must read the target's .pc files, never the host's.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${STIFFIS_CROSS_TRIPLET}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")

# Target programs (ctest, gtest discovery) run under qemu-user. Without -L: the multiarch
# libc6:<arch> that the target libraries pull in provides the dynamic loader under /lib, and
# loader and libc must come from one build. With -L /usr/<triplet> qemu would take the cross
# sysroot's loader (glibc 2.36-8cross1) and then, for libraries the sysroot lacks, the multiarch
# libc (2.36-9+deb12uN): two glibc builds in one process.
set(CMAKE_CROSSCOMPILING_EMULATOR ${STIFFIS_CROSS_QEMU})
