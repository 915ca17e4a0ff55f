# The portable core: no OS calls, no iostreams, no exceptions, no heap in the cycle.
foreach(component fuzzy ruleformat kinematics stiffness canproto cycle)
  add_subdirectory(${component})
endforeach()
