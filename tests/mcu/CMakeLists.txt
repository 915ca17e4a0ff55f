# The Cortex-M4F test image (docs/porting-mcu.md). Two halves of one check:
#  * in the mcu presets (bare metal): the image, the empty image the report subtracts, and the
#    ctest that runs the image under qemu-system-arm (run-image);
#  * in the host build: stiffis-mcu-goldens, which writes the goldens the image checks itself
#    against from the double build, and the test that fails when the committed goldens.h is
#    not what it writes.

# The shipped rules as a constant (the board's rule storage), regenerated when the file changes.
set(rule_file ${PROJECT_SOURCE_DIR}/rules/ur5e_stability.fcl)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${rule_file})
file(READ ${rule_file} STIFFIS_RULE_TEXT)
configure_file(rule_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/rule_text.cpp @ONLY)

# The scenarios, compiled for whichever side this is.
add_library(stiffis_mcu_scenarios STATIC observer.cpp cases.cpp rig.cpp scenarios.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/rule_text.cpp)
target_include_directories(stiffis_mcu_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stiffis_mcu_scenarios PUBLIC stiffis_node stiffis_ruleformat
                      PRIVATE stiffis_core_flags)

if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  stiffis_add_mcu_image(stiffis_mcu_empty empty_main.cpp)
  stiffis_add_mcu_image(stiffis_mcu_image image_main.cpp console.cpp tolerances.cpp)
  target_link_libraries(stiffis_mcu_image PRIVATE stiffis_mcu_scenarios)
  find_program(STIFFIS_QEMU_SYSTEM_ARM qemu-system-arm REQUIRED)
  add_test(NAME mcu_image
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-image $<TARGET_FILE:stiffis_mcu_image>)
  set_tests_properties(mcu_image PROPERTIES LABELS mcu TIMEOUT 120
                       ENVIRONMENT STIFFIS_QEMU_SYSTEM_ARM=${STIFFIS_QEMU_SYSTEM_ARM})
else()
  add_executable(stiffis-mcu-goldens make_goldens.cpp)
  target_link_libraries(stiffis-mcu-goldens PRIVATE stiffis_mcu_scenarios stiffis_warnings)
  # The goldens are the release build's numbers (g++ -O3). Another compiler or -O0 may round a
  # last digit differently, so the sanitizer build (clang, Debug) only runs the scenarios, for
  # ASan and UBSan, and does not compare.
  # A cross build (ARM Linux, under qemu-user) runs them too, without comparing: another libm.
  # Named as a target, the program runs under CMAKE_CROSSCOMPILING_EMULATOR.
  if(CMAKE_CROSSCOMPILING)
    add_test(NAME mcu_goldens_run COMMAND stiffis-mcu-goldens)
    set_tests_properties(mcu_goldens_run PROPERTIES LABELS unit)
  elseif(STIFFIS_SANITIZE)
    add_test(NAME mcu_goldens_run COMMAND sh -c "\"$1\" >/dev/null" sh
                                          $<TARGET_FILE:stiffis-mcu-goldens>)
    set_tests_properties(mcu_goldens_run PROPERTIES LABELS unit)
  else()
    add_test(NAME mcu_goldens_fresh
             COMMAND sh -c "\"$1\" | diff -u \"$2\" - && echo 'goldens.h is current'" sh
                     $<TARGET_FILE:stiffis-mcu-goldens> ${CMAKE_CURRENT_SOURCE_DIR}/goldens.h)
    set_tests_properties(mcu_goldens_fresh PROPERTIES LABELS unit)
  endif()
endif()
