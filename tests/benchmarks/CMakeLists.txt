# Benchmarks side by side with the anchors (fuzzylite 6.0, Orocos KDL) on the same inputs:
#   stiffis-bench      Google Benchmark: ns/op and heap allocations per op
#   stiffis-bench-ops  runs N ops of one workload, for callgrind instruction counts
# tests/benchmarks/report prints docs/performance.md's tables; `report --check` is CI's guard.
if(STIFFIS_SANITIZE)
  return()  # timings and instruction counts of sanitized code would measure the sanitizer
endif()
if(CMAKE_CROSSCOMPILING)
  # Under qemu-user, time and callgrind would measure the emulator; the guard's baseline is x86-64's.
  return()
endif()
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

add_library(stiffis_bench_workloads STATIC workloads.cpp)
target_include_directories(stiffis_bench_workloads SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(stiffis_bench_workloads
  PUBLIC stiffis_fuzzy stiffis_ruleformat stiffis_kinematics stiffis_stiffness stiffis_canproto
         stiffis_cycle stiffis_node stiffis_planner
         PkgConfig::FUZZYLITE ${orocos_kdl_LIBRARIES}
  PRIVATE stiffis_warnings stiffis_test_paths)
# fuzzylite's and KDL's headers are not -Wconversion/-Wshadow clean.
target_compile_options(stiffis_bench_workloads PRIVATE -Wno-conversion -Wno-sign-conversion
                       -Wno-shadow -Wno-old-style-cast -Wno-double-promotion -Wno-pedantic)

add_executable(stiffis-bench bench_main.cpp)
target_link_libraries(stiffis-bench PRIVATE stiffis_bench_workloads benchmark::benchmark
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,stiffis_test_support>" stiffis_warnings)
add_executable(stiffis-bench-ops instructions_main.cpp)
target_link_libraries(stiffis-bench-ops PRIVATE stiffis_bench_workloads stiffis_warnings)
# The kernel's 3x3 eigenvalues (Eigen's computeDirect) against bare computeDirect and Eigen's
# iterative solver.
add_executable(stiffis-bench-eigen3 eigen3_solver_bench.cpp)
target_include_directories(stiffis-bench-eigen3 PRIVATE ${PROJECT_SOURCE_DIR}/lib)
target_link_libraries(stiffis-bench-eigen3 PRIVATE stiffis_stiffness benchmark::benchmark
                      stiffis_warnings)
