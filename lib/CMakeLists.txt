# The portable core: no OS calls, no iostreams, no exceptions, no heap in the cycle.
foreach(component fuzzy ruleformat kinematics stiffness calibration canproto cycle node)
  add_subdirectory(${component})
endforeach()
