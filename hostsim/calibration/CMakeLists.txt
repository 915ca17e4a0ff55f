# Joint- and link-stiffness identification (Dumas et al. 2011; links in the virtual-joint
# method), an offline host fit: records in a
# std::vector, Eigen's dynamic types and solvers (Householder QR, SVD, LevenbergMarquardt from
# Eigen's unsupported modules). Not part of the portable core: it allocates and has no cap.
add_library(stiffis_calibration STATIC src/joint_groups.cpp src/record_set.cpp src/fit.cpp
            src/link_parameters.cpp src/leave_one_out.cpp)
add_library(stiffis::calibration ALIAS stiffis_calibration)
target_include_directories(stiffis_calibration PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(stiffis_calibration PUBLIC stiffis_kinematics stiffis_stiffness Eigen3::Eigen
                      PRIVATE stiffis_warnings)
