# `stiffis studio` end to end (python3, stdlib only; its own page folder, no wasm needed), and
# the studio's WebAssembly core: its API, and its numbers against the native CLI to the last bit
# (node; label `wasm`: they need the wasm preset's build, STIFFIS_STUDIO_DIR, and report
# themselves skipped without it).
# Native builds only: in a cross build the CLI they compare with is the emulated target's, whose
# libm may differ by an ulp (docs/testing.md), and the server has not been tried under qemu-user.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME studio_server
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/studio_server_test.py
                 $<TARGET_FILE:stiffis> ${PROJECT_SOURCE_DIR}/rules/ur5e_stability.fcl
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(studio_server PROPERTIES LABELS unit TIMEOUT 60)

find_program(STIFFIS_NODE NAMES node nodejs)  # comes with emscripten (.ci/deps test)
if(NOT STIFFIS_NODE)
  set(STIFFIS_NODE node)  # the test then fails to start, visibly, where the wasm tests run
endif()
# The StiffisCore API call by call (edits, errors, the writer against convert, the lint).
add_test(NAME studio_core_api
         COMMAND ${STIFFIS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/studio_core_api_test.js
                 ${STIFFIS_STUDIO_DIR} $<TARGET_FILE:stiffis> ${PROJECT_SOURCE_DIR}/rules
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(studio_core_api PROPERTIES LABELS wasm SKIP_RETURN_CODE 77 TIMEOUT 120)
add_test(NAME studio_wasm_bit_identity
         COMMAND ${STIFFIS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/wasm_bit_identity.js
                 ${STIFFIS_STUDIO_DIR} $<TARGET_FILE:stiffis> ${PROJECT_SOURCE_DIR}/rules
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(studio_wasm_bit_identity PROPERTIES LABELS wasm SKIP_RETURN_CODE 77
                     TIMEOUT 120)

# The page in headless Chromium (browser_test.py says what it checks), served by this build's
# `stiffis studio` from the wasm build's page folder. Debian's python3 (/usr/bin) runs it:
# python3-selenium is installed for that interpreter only. Release only, like the package test:
# one browser run per ./tests/run is enough, and the page does not change with the sanitizers.
# Without the wasm build it fails, saying how to build it.
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT STIFFIS_SANITIZE)
  find_program(STIFFIS_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  add_test(NAME studio_browser
           COMMAND ${STIFFIS_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
                   --stiffis $<TARGET_FILE:stiffis> --web-root ${STIFFIS_STUDIO_DIR}
                   --source ${PROJECT_SOURCE_DIR} --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(studio_browser PROPERTIES LABELS browser TIMEOUT 300)
endif()
