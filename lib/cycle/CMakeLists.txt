# The portable control cycle: kernel -> fuzzy engine -> quantized answer, for one joint sample.
# Shared by the firmware (which runs it) and the host simulator (which checks against it).
stiffis_add_core_library(cycle
  src/input_binding.cpp
  src/latency_histogram.cpp
  src/rule_set.cpp
  src/pipeline.cpp
)
target_link_libraries(stiffis_cycle PUBLIC stiffis_fuzzy stiffis_kinematics stiffis_stiffness
                      stiffis_canproto)
