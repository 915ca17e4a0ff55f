# The portable control cycle: kernel -> fuzzy engine -> quantized answer, for one joint sample.
# Shared by the firmware (which runs it) and the host simulator (which checks against it).
stiffis_add_core_library(stiffis_cycle input_binding.cpp latency_histogram.cpp rule_set.cpp
                         pipeline.cpp)
target_link_libraries(stiffis_cycle PUBLIC stiffis_fuzzy stiffis_kinematics stiffis_stiffness
                      stiffis_canproto)
