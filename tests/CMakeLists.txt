find_package(GTest REQUIRED)
include(GoogleTest)

# Cross builds run their tests under qemu-user (cmake/toolchains/). STIFFIS_EMULATED is to them
# what STIFFIS_SANITIZED is to the sanitizer builds: the slowest random-case loops run fewer
# cases (same tolerances), and what the emulator cannot do is left out. The x86-64 builds run
# every case.
if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
  add_compile_definitions(STIFFIS_EMULATED=1)
endif()

# Every test binary links the counting allocator, so any test can prove "zero heap".
add_library(stiffis_test_support STATIC support/allocation_counter.cpp)
target_include_directories(stiffis_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(stiffis_test_support PRIVATE stiffis_warnings)
target_compile_options(stiffis_test_support PRIVATE -Wno-old-style-cast)
add_library(stiffis_test_main OBJECT support/test_main.cpp)
target_link_libraries(stiffis_test_main PRIVATE GTest::gtest stiffis_warnings)

# One precompiled header for every test binary: GoogleTest, Eigen's core and the standard
# headers most tests include. Built once and reused (REUSE_FROM), it spares each of about 90
# test translation units the parse of these headers (measured with g++: the release build's CPU
# time 7.3 -> 6.9 min, the asan build's 9.5 -> 8.4 min). A target whose flags reach into these
# headers (-UNDEBUG, an EIGEN_* macro) opts out with the property DISABLE_PRECOMPILE_HEADERS;
# any other mismatch is an error (g++: -Winvalid-pch under -Werror; clang refuses such a PCH),
# never a silent reparse.
stiffis_find_eigen()
add_library(stiffis_test_pch OBJECT support/test_pch.cpp)
target_link_libraries(stiffis_test_pch PRIVATE GTest::gtest Eigen3::Eigen stiffis_warnings
                      stiffis_test_paths)
target_precompile_headers(stiffis_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <array> <cmath>
                          <cstdint> <cstdio> <fstream> <memory> <random> <sstream> <string> <vector>)

# The repository and build paths, as the string literals STIFFIS_SOURCE_DIR and
# STIFFIS_BINARY_DIR, for every test target that reads a file of the tree. g++ 12 reports a
# false -Warray-bounds inside std::string's inlined append when the left operand of `+` is a
# literal of exactly 15 characters, the short-string capacity, on a branch its length rules out:
# seen when the checkout was /work/ci-clone2 (ruleformat_test_util.h, `std::string(dir) + "/"`),
# so whether the tests built depended on the checkout's path. Under g++ 12 that warning is not
# an error in test code (it is still printed); the libraries and programs keep it as an error.
add_library(stiffis_test_paths INTERFACE)
target_compile_definitions(stiffis_test_paths INTERFACE STIFFIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           STIFFIS_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_compile_options(stiffis_test_paths INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-error=array-bounds>)

# Unity builds: each test binary (one per folder, as far as the tests' flags allow) compiles its
# test sources as one translation unit, which parses the project's headers and generates the
# inline code they share (GoogleTest's assertions, Eigen, std::string) once instead of once per
# file. Measured with g++ -O3 on six ruleformat tests: 16.2 s of CPU apart, 6.9 s as one unit.
# Names at file scope must then be unique within a folder (anonymous namespaces are one per
# unit). OFF compiles each file alone, e.g. to iterate on one test.
option(STIFFIS_TEST_UNITY_BUILD "Compile each test binary's test sources as one translation unit" ON)

# stiffis_add_test(NAME SOURCES... LIBS lib...): a GoogleTest binary registered with CTest.
# The allocator object is linked whole so its operator new/malloc replace the library's.
# SOURCES outside tests/ (a program's own files that a test compiles in) are compiled alone, as
# the program compiles them, never inside the tests' unity unit.
function(stiffis_add_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${STIFFIS_TEST_UNITY_BUILD}
                                           UNITY_BUILD_BATCH_SIZE 0)
  set(tests_dir ${PROJECT_SOURCE_DIR}/tests)
  foreach(source IN LISTS T_UNPARSED_ARGUMENTS)
    cmake_path(ABSOLUTE_PATH source BASE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR} OUTPUT_VARIABLE path)
    cmake_path(IS_PREFIX tests_dir "${path}" NORMALIZE in_tests)
    if(NOT in_tests)
      set_source_files_properties(${source} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
    endif()
  endforeach()
  target_link_libraries(${name} PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,stiffis_test_support>"
                        stiffis_test_main ${T_LIBS} GTest::gtest Eigen3::Eigen stiffis_warnings
                        stiffis_test_paths)
  target_precompile_headers(${name} REUSE_FROM stiffis_test_pch)
  # A test may reach into a module's internals by path: #include "fuzzy/src/aggregate.h".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/lib)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

stiffis_add_test(allocation_counter_test support/allocation_counter_test.cpp)

# stiffis_float_variant(MODULE [LINKS lib...]): stiffis_MODULE_float, a test-only copy of the core
# library stiffis_MODULE compiled from the same sources with STIFFIS_SCALAR=float, linking LINKS
# PUBLIC (the float copies of what MODULE links: the scalar link tag refuses a mix with the double
# archives). It proves the float build in the host's normal build; the MCU image covers the rest.
function(stiffis_float_variant module)
  cmake_parse_arguments(V "" "" "LINKS" ${ARGN})
  get_target_property(sources stiffis_${module} SOURCES)
  get_target_property(dir stiffis_${module} SOURCE_DIR)
  list(TRANSFORM sources PREPEND ${dir}/)
  add_library(stiffis_${module}_float STATIC ${sources})
  target_include_directories(stiffis_${module}_float PUBLIC ${dir}/include PRIVATE ${dir}/src)
  target_link_libraries(stiffis_${module}_float PRIVATE stiffis_core_flags PUBLIC ${V_LINKS})
endfunction()
stiffis_float_variant(scalar)
target_compile_definitions(stiffis_scalar_float PUBLIC STIFFIS_SCALAR=float)

# Tests that need a CAN bus: stiffis_add_vcan_test() runs them on a real vcan0 (native or sandbox).
include(${PROJECT_SOURCE_DIR}/hostsim/vcan/vcan_test.cmake)

foreach(component fuzzy ruleformat kinematics stiffness planner calibration canproto transport cycle node cli docs
                  cli_robot firmware hostsim portability e2e benchmarks studio)
  add_subdirectory(${component})
endforeach()
add_subdirectory(mcu)       # the goldens of the Cortex-M4F image (which the mcu presets run)
add_subdirectory(consumer)  # stiffis from outside: installed and as a sub-project
add_subdirectory(package)   # the .deb with the firmware's service
