# The Debian package (cmake/packaging.cmake), built from this tree by cpack and taken apart in a
# scratch root: deb_package.py says what is checked. The release build only (the package is
# made from it; a sanitized program would need its runtime). In the ARM cross builds the
# package must be arm64 or armhf, its programs run under qemu-user and dpkg-shlibdeps reads
# that architecture's multiarch libraries (.ci/deps cross).
if(NOT STIFFIS_INSTALL OR NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR STIFFIS_SANITIZE)
  return()
endif()
set(_package_arch "")
if(CMAKE_CROSSCOMPILING)
  set(_arch_aarch64-linux-gnu arm64)
  set(_arch_arm-linux-gnueabihf armhf)
  set(_package_arch ${_arch_${CMAKE_LIBRARY_ARCHITECTURE}})
  if(NOT _package_arch)
    return()  # no emulator known to deb_package.py for this target
  endif()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME package_deb
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.py
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_VERSION}
                 ${_package_arch})
set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 120)
