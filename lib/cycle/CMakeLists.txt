# The portable control cycle: kernel -> fuzzy engine -> quantized answer, for one joint sample.
# Shared by the firmware (which runs it) and the host simulator (which checks against it).
set(cycle_sources input_binding.cpp latency_histogram.cpp rule_set.cpp)
set(cycle_links stiffis_fuzzy)
# The pipeline needs the kernel and the codec; lib/CMakeLists.txt adds those folders first.
if(TARGET stiffis_kinematics AND TARGET stiffis_stiffness AND TARGET stiffis_canproto)
  list(APPEND cycle_sources pipeline.cpp)
  list(APPEND cycle_links stiffis_kinematics stiffis_stiffness stiffis_canproto)
endif()
stiffis_add_core_library(stiffis_cycle ${cycle_sources})
target_link_libraries(stiffis_cycle PUBLIC ${cycle_links})
