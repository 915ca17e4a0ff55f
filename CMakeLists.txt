cmake_minimum_required(VERSION 3.25)
project(stiffis VERSION 0.1.0 LANGUAGES CXX)

# One build tree per configuration (see CMakePresets.json): `release` in build/, `asan` in
# build-asan/, `fuzz` (clang + libFuzzer) in build-fuzz/.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(STIFFIS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STIFFIS_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(STIFFIS_TESTS "Build the test suite" ON)

include(cmake/warnings.cmake)
if(STIFFIS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # Line tables are all a sanitizer report needs (FILE:LINE per frame); after the Debug -g this
  # wins and compiles about 9 % faster per translation unit (measured: 7.6 s -> 6.9 s for
  # kdl_differential_test.cpp), about 50 s of a CI run.
  add_compile_options(-g1)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(STIFFIS_SANITIZED=1)
endif()

if(STIFFIS_FUZZ)
  # Instrument the libraries for coverage; the fuzz targets add the libFuzzer driver.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(STIFFIS_SANITIZED=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(lib)
if(STIFFIS_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(firmware)
add_subdirectory(hostsim)
if(STIFFIS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
