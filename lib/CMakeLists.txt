# The portable core: no OS calls, no iostreams, no exceptions, no heap in the cycle.
# A module is built when its directory exists, so modules can be added (node) or moved out
# (calibration) without editing this list's users; cmake/install.cmake exports what was built.
foreach(module scalar fuzzy ruleformat kinematics stiffness planner canproto cycle node)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
