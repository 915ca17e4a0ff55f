# The portable control cycle: kernel -> fuzzy engine -> a Result in engineering units, for one
# joint vector. No wire format here (stiffis::node maps a Result to protocol messages), so the
# cycle does not link the codec.
stiffis_add_core_library(cycle
  src/input_binding.cpp
  src/latency_histogram.cpp
  src/rule_set.cpp
  src/pipeline.cpp
)
target_link_libraries(stiffis_cycle PUBLIC stiffis_fuzzy stiffis_kinematics stiffis_stiffness)
