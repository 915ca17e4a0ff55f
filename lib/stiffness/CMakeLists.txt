# The Jacobian stiffness kernel: compliance, deflection, posture indices, CCT. No heap.
stiffis_add_core_library(stiffis_stiffness
  symmetric_eigen3.cpp
  compliance.cpp
  kernel.cpp
)
target_link_libraries(stiffis_stiffness PUBLIC stiffis_kinematics Eigen3::Eigen)
