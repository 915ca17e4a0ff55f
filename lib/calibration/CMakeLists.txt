# Joint-stiffness identification (Dumas et al. 2011): records, grouping, NNLS and LM fits.
stiffis_add_core_library(stiffis_calibration joint_groups.cpp record_set.cpp fit.cpp)
target_link_libraries(stiffis_calibration PUBLIC stiffis_kinematics Eigen3::Eigen)
