# The Debian package `stiffis` (CPack, DEB generator), for the board the firmware runs on:
#
#   /usr/bin/                              stiffis-firmware, stiffis, stiffis-hostsim
#   /usr/share/stiffis/                    the shipped rules, the robot file, the DBC
#   /etc/stiffis/stiffis.conf              the documented config (a conffile): rule_file names
#                                          /usr/share/stiffis/rules/..., can_interface is can0
#   /lib/systemd/system/                   stiffis-firmware.service
#   /usr/lib/sysusers.d/stiffis.conf       its system user, made by postinst (systemd-sysusers)
#   /usr/share/doc/stiffis/examples/       a systemd-networkd file for can0, a sysctl file
#
# One package: a board needs the firmware and the files it runs with, and the CLI and the
# simulator are two small programs more (the libraries and headers, install component
# `development`, are for building against stiffis, not for the board, and are not packaged).
# Built from the release tree by `cpack --config build/CPackConfig.cmake` (tests/package).
# Included after cmake/install.cmake, whose `runtime` component it packages.
if(NOT TARGET stiffis-firmware)
  return()
endif()

# The package's architecture is the target's, not the build machine's (which is CPack's
# default): Debian's name for the multiarch triplet CMake read from the compiler
# (dpkg-architecture's DEB_HOST_MULTIARCH -> DEB_HOST_ARCH), so a cross toolchain for
# aarch64-linux-gnu or arm-linux-gnueabihf makes an arm64 or armhf package. The triplet, not
# CMAKE_SYSTEM_PROCESSOR: `arm` names armel and armhf alike.
set(_deb_arch_x86_64-linux-gnu amd64)
set(_deb_arch_aarch64-linux-gnu arm64)
set(_deb_arch_arm-linux-gnueabihf armhf)
set(_deb_arch_arm-linux-gnueabi armel)
set(_deb_arch_i386-linux-gnu i386)
set(_triplet "${CMAKE_LIBRARY_ARCHITECTURE}")
if(NOT DEFINED _deb_arch_${_triplet})
  message(STATUS "stiffis: no .deb package: no Debian architecture for the compiler's target "
                 "'${_triplet}' (cmake/packaging.cmake knows x86_64, aarch64, arm(hf), i386)")
  return()
endif()

set(STIFFIS_DEB_PREFIX /usr)
set(STIFFIS_DEB_INTERFACE can0)  # the interface the unit binds to
set(_deb_dir ${PROJECT_BINARY_DIR}/package/deb)
set(_firmware ${PROJECT_SOURCE_DIR}/firmware)

# Component `deb`, left out of a plain `cmake --install` (EXCLUDE_FROM_ALL): the unit names
# /usr/bin and /etc/stiffis, which are the package's paths, not an arbitrary prefix's.
stiffis_write_installed_config(
  ${_deb_dir}/stiffis.conf ${STIFFIS_DEB_PREFIX}/${CMAKE_INSTALL_DATADIR}/stiffis/rules
  INTERFACE ${STIFFIS_DEB_INTERFACE})
install(FILES ${_deb_dir}/stiffis.conf DESTINATION /etc/stiffis COMPONENT deb EXCLUDE_FROM_ALL)
install(FILES ${_firmware}/stiffis-firmware.service DESTINATION /lib/systemd/system
        COMPONENT deb EXCLUDE_FROM_ALL)
install(FILES ${_firmware}/stiffis-sysusers.conf DESTINATION lib/sysusers.d RENAME stiffis.conf
        COMPONENT deb EXCLUDE_FROM_ALL)
install(FILES ${_firmware}/80-can0.network ${_firmware}/60-stiffis-rmem.conf
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples COMPONENT deb EXCLUDE_FROM_ALL)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME stiffis)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "stiffis maintainers" CACHE STRING "The .deb's Maintainer field")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "posture stiffness and fuzzy stability of a robot arm, over SocketCAN")
string(CONCAT CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "stiffis-firmware answers every joint sample on a CAN bus with the arm's Cartesian\n"
    "stiffness, its deflection under the working load and a fuzzy stability rating, as a\n"
    "systemd service (stiffis-firmware.service). The package also holds the stiffis CLI\n"
    "(check, evaluate, convert and plot rule files; calibrate joint stiffness), the robot\n"
    "simulator stiffis-hostsim, the shipped UR5e rules and the CAN database.")
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${_deb_arch_${_triplet}})
# Stated, not dpkg-shlibdeps at packaging time: shlibdeps needs the target architecture's
# libraries registered with dpkg, which a cross build from Debian's cross compilers does not
# have. The names are the same on every Debian architecture, one version is not: on armhf the
# unwinder's symbols are versioned GCC_3.5 (ARM EABI), so dpkg-shlibdeps asks libgcc-s1 >= 3.5
# there. tests/package checks this list against dpkg-shlibdeps on each architecture's package.
set(_libgcc_version 3.0)
if(_triplet STREQUAL "arm-linux-gnueabihf")
  set(_libgcc_version 3.5)
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6 (>= 2.35), libgcc-s1 (>= ${_libgcc_version}), \
libpng16-16 (>= 1.6.2-1), libstdc++6 (>= 11)")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # stiffis_0.1.0_amd64.deb
set(CPACK_PACKAGING_INSTALL_PREFIX ${STIFFIS_DEB_PREFIX})
set(CPACK_STRIP_FILES ON)  # with CMAKE_STRIP, the target's strip when cross-compiling
set(CPACK_INSTALL_CMAKE_PROJECTS "${PROJECT_BINARY_DIR};stiffis;runtime;/"
                                 "${PROJECT_BINARY_DIR};stiffis;deb;/")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${_firmware}/deb/conffiles ${_firmware}/deb/postinst
                                       ${_firmware}/deb/prerm ${_firmware}/deb/postrm)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)  # scripts 0755, conffiles 0644
set(CPACK_OUTPUT_CONFIG_FILE ${PROJECT_BINARY_DIR}/CPackConfig.cmake)
set(CPACK_PACKAGE_DIRECTORY ${_deb_dir})
include(CPack)
