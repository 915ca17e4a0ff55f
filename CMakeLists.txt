cmake_minimum_required(VERSION 3.25)
project(stiffis VERSION 0.1.0 LANGUAGES CXX)

# One build tree per configuration (see CMakePresets.json): `release` in build/, `asan` in
# build-asan/, `fuzz` (clang + libFuzzer) in build-fuzz/.
#
# Used from another project (add_subdirectory, FetchContent) stiffis builds only its libraries:
# tests, benchmarks, the host programs and -Werror default to ON only when stiffis is the
# top-level project, so a consumer needs neither GoogleTest, fuzzylite, KDL nor libpng. Installed,
# it is found with find_package(stiffis COMPONENTS ...) (cmake/install.cmake).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(STIFFIS_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STIFFIS_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
option(STIFFIS_TESTS "Build the test suite and the benchmarks (GoogleTest, fuzzylite, KDL)"
       ${PROJECT_IS_TOP_LEVEL})
option(STIFFIS_PROGRAMS
       "Build stiffis-firmware and the host programs stiffis and stiffis-hostsim (libpng)"
       ${PROJECT_IS_TOP_LEVEL})
option(STIFFIS_WERROR "Treat the project's own warnings as errors" ${PROJECT_IS_TOP_LEVEL})
option(STIFFIS_INSTALL "Generate the install rules and the find_package(stiffis) package"
       ${PROJECT_IS_TOP_LEVEL})
# The arithmetic type of every core library (lib/scalar carries it to the others and to the
# installed package). float is for targets whose FPU is single precision only (Cortex-M4F),
# where double runs in software 10-50x slower.
set(STIFFIS_SCALAR double CACHE STRING "Arithmetic type of the core libraries: double or float")
set_property(CACHE STIFFIS_SCALAR PROPERTY STRINGS double float)
if(NOT STIFFIS_SCALAR STREQUAL "double" AND NOT STIFFIS_SCALAR STREQUAL "float")
  message(FATAL_ERROR "STIFFIS_SCALAR is '${STIFFIS_SCALAR}': the accepted values are double and "
                      "float")
endif()
if(STIFFIS_TESTS AND NOT STIFFIS_PROGRAMS AND NOT STIFFIS_FUZZ)
  message(FATAL_ERROR "STIFFIS_TESTS=ON needs STIFFIS_PROGRAMS=ON: the tests drive the programs")
endif()

include(GNUInstallDirs)
include(cmake/dependencies.cmake)
include(cmake/warnings.cmake)
# The same arithmetic on every target: g++ fuses a * b + c into one FMA where the CPU has it
# (aarch64; x86-64's baseline has none), which rounds once instead of twice. The host simulator
# checks the firmware's answers byte for byte, whatever CPU each runs on, and on aarch64 fused
# products printed other last digits (stability 15.233368140133768 for ...766) and left z x z
# at 6e-18 instead of 0.
add_compile_options(-ffp-contract=off)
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

# Each directory finds the packages its own targets use (Eigen in the modules that need it,
# libpng in hostsim/, GoogleTest in tests/), so a component pulls in only its own dependencies.
# Bare metal (the mcu presets): one core, so node::SharedState's 64-bit atomics are made
# indivisible by masking interrupts (firmware/mcu provides the __atomic_*_8 functions); the
# node's four latency histograms cover 2^24 ns (16.8 ms) instead of all of uint64, in 32-bit
# (saturating) buckets: 2.5 KiB each, not 15.
# The fuzzy capacities are sized for the shipped rules (3 inputs x 3 terms, 27 rules, one output
# sampled at 101 points: 3 x 112 padded samples cached) with room for a few more rules and terms,
# not for the host's 64 rules: a bigger rule file is refused at load time, naming the limit.
# The engine's centroid runs in one plain lane: the M4 has no SIMD for the vector extension.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  add_compile_definitions(
    STIFFIS_FUZZY_SCALAR_LANES STIFFIS_NODE_ATOMICS_BY_IRQ_MASK STIFFIS_LATENCY_RANGE_BITS=24 STIFFIS_LATENCY_BUCKET_BITS=32
    STIFFIS_FUZZY_MAX_OUTPUTS=1 STIFFIS_FUZZY_MAX_TERMS=5 STIFFIS_FUZZY_MAX_RULES=32
    STIFFIS_FUZZY_MAX_RULE_BLOCKS=1 STIFFIS_FUZZY_MAX_POINTS=8 STIFFIS_FUZZY_SAMPLE_CACHE=336)
endif()
add_subdirectory(lib)
# Bare metal builds for size (-Os), but the kernel's fixed-size Eigen arithmetic at -Os stays
# out of line: at -O2 the float kernel took 6,005 instructions instead of 15,181 for +1.4 KiB of
# flash (kinematics and stiffness). The engine at -O2 saved 531 for +7.9 KiB: it stays at -Os.
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  target_compile_options(stiffis_kinematics PRIVATE -O2)
  target_compile_options(stiffis_stiffness PRIVATE -O2)
endif()
# The wasm preset: the core, the lint and their C ABI for the `stiffis studio` page, nothing else
# (a project that builds stiffis for the web as its sub-project gets the libraries only).
if(CMAKE_SYSTEM_NAME STREQUAL "Emscripten" AND PROJECT_IS_TOP_LEVEL)
  add_subdirectory(hostsim/studio/wasm)
  return()
endif()
# The mcu presets (cmake/toolchains/arm-none-eabi-cortex-m4f.cmake): the core, the Cortex-M4F
# board support and the bare-metal test image under qemu-system-arm, nothing else (a bare-metal
# project that builds stiffis as its sub-project gets the libraries only).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic" AND PROJECT_IS_TOP_LEVEL)
  enable_testing()
  add_subdirectory(firmware/mcu)
  add_subdirectory(tests/mcu)
  return()
endif()
if(STIFFIS_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
# firmware/ holds the SocketCAN transport library (Linux only) and, with STIFFIS_PROGRAMS, the
# firmware program.
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(firmware)
endif()
if(STIFFIS_PROGRAMS)
  add_subdirectory(hostsim)
endif()
include(cmake/emulated_programs.cmake)
if(STIFFIS_TESTS)
  enable_testing()
  stiffis_find_eigen()  # some tests use Eigen directly
  add_subdirectory(tests)
endif()
if(STIFFIS_INSTALL)
  include(cmake/install.cmake)
  include(cmake/packaging.cmake)  # the .deb: needs install.cmake's components
endif()
