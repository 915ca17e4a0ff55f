# Text for people and files: the writers (FCL, .fis, robot file), the numbers of diagnostics and
# the bind-error messages. Kept out of the cycle libraries so that a microcontroller image, which
# links only those, carries no floating-point printf or to_chars. Still no heap, no exceptions,
# no OS calls: the host programs and the WebAssembly core both use it.
stiffis_add_core_library(text
  src/number.cpp
  src/shortest_fallback.cpp
  src/diagnostic.cpp
  src/rule_tree.cpp
  src/fcl_writer.cpp
  src/fis_writer.cpp
  src/rule_writer.cpp
  src/robot_file_writer.cpp
  src/bind_error.cpp
)
# The writers spell shapes and keywords as the readers do: ruleformat's private spelling tables.
target_include_directories(stiffis_text PRIVATE ${PROJECT_SOURCE_DIR}/lib/ruleformat/src)
target_link_libraries(stiffis_text PUBLIC stiffis_ruleformat stiffis_kinematics stiffis_cycle)
