# Rule file formats: IEC 61131-7 FCL and MATLAB .fis, read into fuzzy::System (the writers are
# stiffis::text, lib/text, with the rest of the floating-point formatting).
# No heap, no exceptions, no OS calls (the core's rules).
stiffis_add_core_library(ruleformat
  src/text.cpp
  src/decimal_fallback.cpp
  src/echo.cpp
  src/reserved_words.cpp
  src/units.cpp
  src/sink.cpp
  src/system_reset.cpp
  src/fcl_lexer.cpp
  src/fcl_reader.cpp
  src/fis_reader.cpp
  src/ruleformat.cpp
)
target_link_libraries(stiffis_ruleformat PUBLIC stiffis_fuzzy)
