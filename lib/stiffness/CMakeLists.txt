# The Jacobian stiffness kernel: compliance, deflection, posture indices, CCT. No heap.
stiffis_add_core_library(stiffness
  src/compliance.cpp
  src/kernel.cpp
  src/link_compliance.cpp
)
stiffis_find_eigen()
target_link_libraries(stiffis_stiffness PUBLIC stiffis_kinematics Eigen3::Eigen)
