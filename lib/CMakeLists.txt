# The portable core: no OS calls, no iostreams, no exceptions, no heap in the cycle.
foreach(component fuzzy ruleformat kinematics stiffness calibration canproto cycle)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
