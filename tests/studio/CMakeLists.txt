# `stiffis studio` end to end (python3, stdlib only; its own page folder, no wasm needed), and
# the studio's WebAssembly core against the native CLI to the last bit (node; label `wasm`: it
# needs the wasm preset's build, STIFFIS_STUDIO_DIR, and reports itself skipped without it).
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
add_test(NAME studio_wasm_bit_identity
         COMMAND ${STIFFIS_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/wasm_bit_identity.js
                 ${STIFFIS_STUDIO_DIR} $<TARGET_FILE:stiffis> ${PROJECT_SOURCE_DIR}/rules
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(studio_wasm_bit_identity PROPERTIES LABELS wasm SKIP_RETURN_CODE 77
                     TIMEOUT 120)
