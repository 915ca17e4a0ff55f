# The Jacobian stiffness kernel: compliance, deflection, posture indices, CCT. No heap.
stiffis_add_core_library(stiffness
  src/symmetric_eigen3.cpp
  src/compliance.cpp
  src/kernel.cpp
)
stiffis_find_eigen()
target_link_libraries(stiffis_stiffness PUBLIC stiffis_kinematics Eigen3::Eigen)
