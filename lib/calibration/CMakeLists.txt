# Joint-stiffness identification (Dumas et al. 2011): records, grouping, NNLS and LM fits.
stiffis_add_core_library(calibration
  src/joint_groups.cpp
  src/record_set.cpp
  src/fit.cpp
)
stiffis_find_eigen()
target_link_libraries(stiffis_calibration PUBLIC stiffis_kinematics Eigen3::Eigen)
