# Rule file formats: IEC 61131-7 FCL and MATLAB .fis, read into and written from fuzzy::System.
# No heap, no exceptions, no OS calls (the core's rules); writers emit into a TextSink.
stiffis_add_core_library(stiffis_ruleformat
  text.cpp
  echo.cpp
  reserved_words.cpp
  units.cpp
  sink.cpp
  system_reset.cpp
  rule_tree.cpp
  fcl_lexer.cpp
  fcl_reader.cpp
  fcl_writer.cpp
  fis_reader.cpp
  fis_writer.cpp
  ruleformat.cpp
)
target_link_libraries(stiffis_ruleformat PUBLIC stiffis_fuzzy)
