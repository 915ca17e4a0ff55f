# Host-side programs: the `stiffis` CLI for people who edit rule files, the robot simulator
# (`stiffis-hostsim`) and the vcan sandbox.
add_executable(stiffis
  cli/main.cpp cli/cmd_check.cpp cli/cmd_eval.cpp cli/cmd_convert.cpp cli/cmd_surface.cpp
  cli/cmd_kin.cpp cli/cmd_stiffness.cpp cli/cmd_calibrate.cpp cli/robot_input.cpp
  cli/args.cpp cli/csv.cpp)
target_link_libraries(stiffis PRIVATE stiffis_warnings)
foreach(lib stiffis_fuzzy stiffis_ruleformat stiffis_kinematics stiffis_stiffness stiffis_calibration)
  if(TARGET ${lib})
    target_link_libraries(stiffis PRIVATE ${lib})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
