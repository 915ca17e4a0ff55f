# UR/6R kinematics: robot models and presets, the robot file, one-pass FK + Jacobian, dJ/dq,
# singularity factors. No heap, no OS calls.
stiffis_add_core_library(stiffis_kinematics
  robot_model.cpp
  ur_presets.cpp
  chain.cpp
  forward_kinematics.cpp
  ur_singularity.cpp
  robot_file.cpp
)
target_link_libraries(stiffis_kinematics PUBLIC Eigen3::Eigen)
