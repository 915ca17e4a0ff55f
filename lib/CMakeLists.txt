# The portable core: no OS calls, no iostreams, no exceptions, no heap in the cycle.
# A module is built when its directory exists, so modules can be added (node) or moved out
# (calibration) without editing this list's users; cmake/install.cmake exports what was built.
# text is not part of what a microcontroller links: it formats floating-point numbers (the writers,
# the numbers of diagnostics) for the host programs and the WebAssembly core.
foreach(module scalar fuzzy ruleformat kinematics stiffness planner canproto cycle node text)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
