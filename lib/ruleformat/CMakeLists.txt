# Rule file formats: IEC 61131-7 FCL and MATLAB .fis, read into and written from fuzzy::System.
# No heap, no exceptions, no OS calls (the core's rules); writers emit into a TextSink.
stiffis_add_core_library(ruleformat
  src/text.cpp
  src/decimal_fallback.cpp
  src/echo.cpp
  src/reserved_words.cpp
  src/units.cpp
  src/sink.cpp
  src/system_reset.cpp
  src/rule_tree.cpp
  src/fcl_lexer.cpp
  src/fcl_reader.cpp
  src/fcl_writer.cpp
  src/fis_reader.cpp
  src/fis_writer.cpp
  src/ruleformat.cpp
)
target_link_libraries(stiffis_ruleformat PUBLIC stiffis_fuzzy)
