# UR/6R kinematics: robot models and presets, the robot file, one-pass FK + Jacobian, dJ/dq,
# singularity factors, closed-form UR inverse kinematics. No heap, no OS calls.
stiffis_add_core_library(kinematics
  src/robot_model.cpp
  src/ur_presets.cpp
  src/chain.cpp
  src/forward_kinematics.cpp
  src/ur_singularity.cpp
  src/ur_inverse_kinematics.cpp
  src/robot_file.cpp
)
stiffis_find_eigen()
target_link_libraries(stiffis_kinematics PUBLIC Eigen3::Eigen)
