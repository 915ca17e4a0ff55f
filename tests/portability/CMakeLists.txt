# The core (lib/) must build for a microcontroller later: check what its archives really call.
# Checked in the optimized build, the one a target would use: at -O0 (the sanitizer build)
# Eigen also emits its aligned_malloc for dynamic-size branches of PartialPivLU that fixed-size
# matrices never take (the zero-heap tests, incl. EIGEN_RUNTIME_NO_MALLOC, prove they are not).

# The core formats no floating-point number (a microcontroller's newlib-nano printf prints nothing
# for %g without 10-20 KiB of float printf): that is stiffis::text's job. The sources are read,
# not the archives, since snprintf is the same symbol whatever its format. Runs in every build.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(float_text_check ${CMAKE_CURRENT_SOURCE_DIR}/check_core_float_text.py)
set(core_source_dirs "")
foreach(module scalar fuzzy ruleformat kinematics stiffness canproto cycle node planner)
  list(APPEND core_source_dirs ${PROJECT_SOURCE_DIR}/lib/${module})
endforeach()
add_test(NAME core_formats_no_floats COMMAND ${Python3_EXECUTABLE} ${float_text_check}
                                             ${core_source_dirs})
# ... and the check must be able to fail: the sample's %g and to_chars, exactly those two, and
# lib/text, which does format numbers, are refused.
add_test(NAME core_formats_no_floats_rejects_a_g
         COMMAND bash -c [=[out=$("$0" "$1" "$2" 2>&1); rc=$?; echo "$out";
                           [ $rc -eq 1 ] && grep -q "'%g'" <<<"$out" &&
                           grep -q "'to_chars('" <<<"$out" && grep -q '^2 floating' <<<"$out"]=]
                 ${Python3_EXECUTABLE} ${float_text_check}
                 ${CMAKE_CURRENT_SOURCE_DIR}/float_text_sample.cpp)
add_test(NAME core_formats_no_floats_rejects_the_text_target
         COMMAND bash -c [=[out=$("$0" "$1" "$2" 2>&1); rc=$?; echo "$out";
                           [ $rc -eq 1 ] && grep -q "'%.17g'" <<<"$out"]=]
                 ${Python3_EXECUTABLE} ${float_text_check} ${PROJECT_SOURCE_DIR}/lib/text)
set_tests_properties(core_formats_no_floats core_formats_no_floats_rejects_a_g
                     core_formats_no_floats_rejects_the_text_target PROPERTIES LABELS unit)

if(STIFFIS_SANITIZE)
  return()
endif()
set(core_archives "")
# stiffis_text too: it formats numbers (snprintf, to_chars), but calls no OS and takes no heap.
foreach(lib stiffis_fuzzy stiffis_ruleformat stiffis_kinematics stiffis_stiffness stiffis_planner
            stiffis_canproto stiffis_cycle stiffis_node stiffis_text)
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
