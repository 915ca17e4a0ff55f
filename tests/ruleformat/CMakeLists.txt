# Rule file formats: readers, writers, the shipped files, the malformed corpus, fuzzylite.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

stiffis_add_test(ruleformat_fcl_test fcl_test.cpp LIBS stiffis_text)
stiffis_add_test(ruleformat_fis_test fis_test.cpp LIBS stiffis_text)
stiffis_add_test(ruleformat_malformed_test malformed_test.cpp LIBS stiffis_text)
stiffis_add_test(ruleformat_fuzzylite_test fuzzylite_test.cpp LIBS stiffis_text
                 PkgConfig::FUZZYLITE)
stiffis_add_test(ruleformat_property_test property_test.cpp LIBS stiffis_text)
stiffis_add_test(ruleformat_location_test location_test.cpp LIBS stiffis_text)
stiffis_add_test(ruleformat_message_test message_test.cpp LIBS stiffis_ruleformat)
# The <charconv>-free number text of builds without it (wasm), against <charconv>.
stiffis_add_test(ruleformat_decimal_fallback_test decimal_fallback_test.cpp LIBS stiffis_text)
# Every enum value through both formats' spelling tables, by value.
stiffis_add_test(ruleformat_spelling_test spelling_test.cpp LIBS stiffis_text)
# The caret excerpt of the host CLI's diagnostics (hostsim/cli/source_excerpt.cpp, no CLI deps).
stiffis_add_test(ruleformat_excerpt_test excerpt_test.cpp
                 ${PROJECT_SOURCE_DIR}/hostsim/cli/source_excerpt.cpp LIBS stiffis_fuzzy)
target_include_directories(ruleformat_excerpt_test PRIVATE ${PROJECT_SOURCE_DIR}/hostsim/cli)
# Units across a conversion, read back by the host CLI's own unit reader.
stiffis_add_test(ruleformat_units_test units_test.cpp ${PROJECT_SOURCE_DIR}/hostsim/cli/plot/units.cpp
                 LIBS stiffis_text)
target_include_directories(ruleformat_units_test PRIVATE ${PROJECT_SOURCE_DIR}/hostsim/cli)
