# The stiffness kernel: identities, definitions of every index, near-singular sweeps, input
# rejection, the CCT against finite differences, zero heap (counting allocator and Eigen's own
# runtime malloc check).
stiffis_add_test(stiffness_test kernel_test.cpp kernel_eigenvalues_test.cpp cct_test.cpp
                 link_compliance_test.cpp LIBS stiffis_stiffness)
target_include_directories(stiffness_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)

# Eigen checks "no malloc" only in code compiled with EIGEN_RUNTIME_NO_MALLOC and assertions on,
# so this test compiles the kernel's sources itself with both (whatever the build type): a
# binary of its own, without the tests' precompiled header.
set(kernel_sources)
foreach(src robot_model ur_presets chain forward_kinematics ur_singularity robot_file)
  list(APPEND kernel_sources ${PROJECT_SOURCE_DIR}/lib/kinematics/src/${src}.cpp)
endforeach()
foreach(src compliance kernel link_compliance)
  list(APPEND kernel_sources ${PROJECT_SOURCE_DIR}/lib/stiffness/src/${src}.cpp)
endforeach()
stiffis_add_test(stiffness_eigen_no_malloc_test eigen_no_malloc_test.cpp ${kernel_sources}
                 LIBS stiffis_scalar Eigen3::Eigen)
target_include_directories(stiffness_eigen_no_malloc_test PRIVATE
  ${PROJECT_SOURCE_DIR}/lib/kinematics/include ${PROJECT_SOURCE_DIR}/lib/stiffness/include
  ${PROJECT_SOURCE_DIR}/lib/stiffness/src ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(stiffness_eigen_no_malloc_test PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_options(stiffness_eigen_no_malloc_test PRIVATE -UNDEBUG)
# Eigen in the tests' precompiled header was compiled without both.
set_target_properties(stiffness_eigen_no_malloc_test PROPERTIES DISABLE_PRECOMPILE_HEADERS ON)

# The kernel in float (the MCU's scalar), from the same sources: test-only copies of kinematics
# and stiffness (tests/CMakeLists.txt: stiffis_float_variant), checked against the identities.
stiffis_float_variant(kinematics LINKS stiffis_scalar_float Eigen3::Eigen)
stiffis_float_variant(stiffness LINKS stiffis_kinematics_float Eigen3::Eigen)
stiffis_add_test(stiffness_float_kernel_test float_kernel_test.cpp LIBS stiffis_stiffness_float)
