# stiffis_core.js + stiffis_core.wasm: the core (fuzzy, ruleformat, kinematics, stiffness, the
# cycle's input binding, text: the writers and the numbers of messages) and the lint of `stiffis
# check`, behind a small C ABI of JSON strings and typed arrays, for the `stiffis studio` page.
# Built only by the `wasm` preset (Debian's emscripten), into build-wasm/studio/ next to a copy of
# the page (hostsim/studio/web/).
set(cli_dir ${PROJECT_SOURCE_DIR}/hostsim/cli)
set(studio_dir ${PROJECT_BINARY_DIR}/studio)

# The study's five postures and the firmware's default bindings and load, read from the files
# that define them (not retyped): hostsim/trajectories/study_postures.csv (its distinct joint
# rows, in order) and firmware/stiffis.conf (input.NAME = QUANTITY, working_load_n,
# damping_ratio, surface_normal).
set(postures_csv ${PROJECT_SOURCE_DIR}/hostsim/trajectories/study_postures.csv)
set(firmware_conf ${PROJECT_SOURCE_DIR}/firmware/stiffis.conf)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${postures_csv} ${firmware_conf})
file(STRINGS ${postures_csv} rows REGEX "^[-+0-9.]")
set(seen "")
set(STUDIO_POSTURES "")
foreach(row IN LISTS rows)
  string(REPLACE "," ";" fields "${row}")
  list(SUBLIST fields 0 6 q)
  list(JOIN q ", " q_text)
  if(NOT q_text IN_LIST seen)
    list(APPEND seen "${q_text}")
    list(LENGTH seen n)
    string(APPEND STUDIO_POSTURES "    {\"posture ${n}\", {${q_text}}},\n")
  endif()
endforeach()
list(LENGTH seen n)
if(NOT n EQUAL 5)
  message(FATAL_ERROR "${postures_csv}: expected the study's 5 distinct postures, found ${n}")
endif()
file(STRINGS ${firmware_conf} bindings REGEX "^input\\.[A-Za-z0-9_]+ *= *[a-z_]+ *$")
set(STUDIO_BINDINGS "")
foreach(line IN LISTS bindings)
  string(REGEX REPLACE "^input\\.([A-Za-z0-9_]+) *= *([a-z_]+) *$" "\\1;\\2" pair "${line}")
  list(GET pair 0 name)
  list(GET pair 1 quantity)
  string(APPEND STUDIO_BINDINGS "    {\"${name}\", \"${quantity}\"},\n")
endforeach()
foreach(key working_load_n damping_ratio surface_normal)
  file(STRINGS ${firmware_conf} line REGEX "^${key} *=")
  string(REGEX REPLACE "^${key} *= *" "" value "${line}")
  string(STRIP "${value}" value)
  string(REGEX REPLACE " +" ", " value "${value}")
  if(value STREQUAL "")
    message(FATAL_ERROR "${firmware_conf}: no '${key} = ...' line")
  endif()
  string(TOUPPER "STUDIO_${key}" variable)
  set(${variable} "${value}")
endforeach()
configure_file(studio_defaults.h.in ${CMAKE_CURRENT_BINARY_DIR}/studio_defaults.h @ONLY)

add_executable(stiffis_studio_core
  studio_core.cpp json_writer.cpp model_json.cpp aggregated_set.cpp
  ${cli_dir}/lint/lint.cpp ${cli_dir}/lint/rule_view.cpp ${cli_dir}/lint/term_shape.cpp
  ${cli_dir}/lint/trend_spec.cpp ${cli_dir}/rule_writer.cpp ${cli_dir}/plot/units.cpp)
target_include_directories(stiffis_studio_core PRIVATE ${cli_dir} ${PROJECT_SOURCE_DIR}/firmware
                           ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(stiffis_studio_core PRIVATE stiffis_core_flags stiffis_fuzzy
                      stiffis_ruleformat stiffis_text stiffis_kinematics stiffis_stiffness
                      stiffis_cycle)
# A fixed memory, no growth: the rule text buffer (4 MiB, the CLI's rule-file limit), two number
# buffers (1 MiB each) and the Systems are static; 32 MiB leaves room for the JSON strings.
target_link_options(stiffis_studio_core PRIVATE
  -sMODULARIZE=1 -sEXPORT_NAME=StiffisCoreModule -sALLOW_MEMORY_GROWTH=0
  -sINITIAL_MEMORY=33554432 -sTOTAL_STACK=1048576 -sFILESYSTEM=0 -sENVIRONMENT=web,node
  -sEXPORTED_RUNTIME_METHODS=UTF8ToString -sDISABLE_EXCEPTION_CATCHING=1)
set_target_properties(stiffis_studio_core PROPERTIES OUTPUT_NAME stiffis_core SUFFIX ".js"
                      RUNTIME_OUTPUT_DIRECTORY ${studio_dir})
# emcc's link runs node scripts that require('acorn'): Debian's node-acorn is in
# /usr/share/nodejs, which Debian's node searches but another node (NodeSource's, say) does not.
set_target_properties(stiffis_studio_core PROPERTIES
                      CXX_LINKER_LAUNCHER "${CMAKE_COMMAND};-E;env;NODE_PATH=/usr/share/nodejs")
# The wrapper the page codes against, the page itself when it is there, and the .wasm as
# base64 for file:// pages (stage_studio.js says why).
# On every build (a few ms), so that an edit of the page or the wrapper needs no relink.
add_custom_target(stiffis_studio ALL
  COMMAND ${NODE_JS_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/stage_studio.js
          ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/hostsim/studio/web ${studio_dir}
  DEPENDS stiffis_studio_core
  COMMENT "Staging the studio page in ${studio_dir}"
  VERBATIM)
