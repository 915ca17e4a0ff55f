# The core (lib/) must build for a microcontroller later: check what its archives really call.
# Checked in the optimized build, the one a target would use: at -O0 (the sanitizer build)
# Eigen also emits its aligned_malloc for dynamic-size branches of PartialPivLU that fixed-size
# matrices never take (the zero-heap tests, incl. EIGEN_RUNTIME_NO_MALLOC, prove they are not).
if(STIFFIS_SANITIZE)
  return()
endif()
set(core_archives "")
foreach(lib stiffis_fuzzy stiffis_ruleformat stiffis_kinematics stiffis_stiffness stiffis_planner
            stiffis_canproto stiffis_cycle stiffis_node)
  list(APPEND core_archives $<TARGET_FILE:${lib}>)
endforeach()
add_test(NAME core_portability
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-core-symbols ${core_archives})
set_tests_properties(core_portability PROPERTIES LABELS unit)

# The check itself must be able to fail: an archive that calls fopen and throws is refused.
add_library(portability_negative_sample STATIC negative_sample.cpp)
add_test(NAME core_portability_rejects_os_calls
         COMMAND bash -c [=[out=$("$0" "$1" 2>&1); rc=$?; echo "$out";
                           [ $rc -eq 1 ] && grep -q fopen <<<"$out" && grep -q __cxa_throw <<<"$out"]=]
                 ${CMAKE_CURRENT_SOURCE_DIR}/check-core-symbols
                 $<TARGET_FILE:portability_negative_sample>)
set_tests_properties(core_portability_rejects_os_calls PROPERTIES LABELS unit)

# ... and so must a library it cannot read: nm failing (not an archive, no such file) is a
# failure, not "ok (0 external symbols)".
add_test(NAME core_portability_rejects_unreadable_archives
         COMMAND bash -c [=[out=$("$0" "$1" "$2" 2>&1); rc=$?; echo "$out";
                           [ $rc -eq 1 ] && [ "$(grep -c 'nm failed' <<<"$out")" -eq 2 ] &&
                           ! grep -q ': ok' <<<"$out"]=]
                 ${CMAKE_CURRENT_SOURCE_DIR}/check-core-symbols ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt
                 ${CMAKE_CURRENT_BINARY_DIR}/no-such-archive.a)
set_tests_properties(core_portability_rejects_unreadable_archives PROPERTIES LABELS unit)
