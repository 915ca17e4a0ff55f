# stiffis-hostsim: plays the robot on a CAN interface and checks every answer of the firmware.
# The pieces that need no bus (trajectories, pacing, statistics, fault plan, plot, options) are a
# library of their own so tests/hostsim can test them without a CAN interface.
add_library(stiffis_hostsim_core STATIC
  trajectory.cpp periodic_clock.cpp latency_stats.cpp fault_plan.cpp svg_plot.cpp options.cpp)
target_include_directories(stiffis_hostsim_core PUBLIC ${PROJECT_SOURCE_DIR}/hostsim)
# The Linux clocks are the firmware's (firmware/loop/linux_clock.h), so the two cannot differ.
target_link_libraries(stiffis_hostsim_core PUBLIC Eigen3::Eigen stiffis_loop_base
                      PRIVATE stiffis_hostio stiffis_svg_canvas stiffis_warnings)

set(_hostsim_needs stiffis_canproto stiffis_node stiffis_transport stiffis_cycle stiffis_kinematics
    stiffis_stiffness stiffis_fuzzy stiffis_ruleformat stiffis_loop)
set(_hostsim_ready TRUE)
foreach(lib ${_hostsim_needs})
  if(NOT TARGET ${lib})
    set(_hostsim_ready FALSE)
  endif()
endforeach()
if(_hostsim_ready)
  find_package(Threads REQUIRED)
  add_executable(stiffis-hostsim main.cpp simulator.cpp expected_pipeline.cpp bus_log.cpp
    bus_listener.cpp)
  target_link_libraries(stiffis-hostsim PRIVATE stiffis_hostsim_core stiffis_hostio ${_hostsim_needs}
                        Threads::Threads
                        stiffis_warnings)
else()
  message(STATUS "stiffis-hostsim: waiting for ${_hostsim_needs}")
endif()
