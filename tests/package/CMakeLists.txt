# The Debian package (cmake/packaging.cmake), built from this tree by cpack and taken apart in a
# scratch root: deb_package.py says what is checked. The release build only (the package is
# made from it; a sanitized program would need its runtime), and not when cross-compiling: the
# test runs the packaged programs and dpkg-shlibdeps for the build machine's architecture.
if(NOT STIFFIS_INSTALL OR NOT CMAKE_BUILD_TYPE STREQUAL "Release" OR STIFFIS_SANITIZE
   OR CMAKE_CROSSCOMPILING)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME package_deb
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/deb_package.py
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/deb ${PROJECT_VERSION})
set_tests_properties(package_deb PROPERTIES LABELS package TIMEOUT 120)
