# Rule file formats: readers, writers, the shipped files, the malformed corpus, fuzzylite.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

stiffis_add_test(ruleformat_test fcl_test.cpp fis_test.cpp malformed_test.cpp fuzzylite_test.cpp
                 property_test.cpp location_test.cpp message_test.cpp
                 # the <charconv>-free number text of builds without it (wasm), against <charconv>
                 decimal_fallback_test.cpp
                 # every enum value through both formats' spelling tables, by value
                 spelling_test.cpp
                 # the caret excerpt of the host CLI's diagnostics (no CLI deps)
                 excerpt_test.cpp ${PROJECT_SOURCE_DIR}/hostsim/cli/source_excerpt.cpp
                 # units across a conversion, read back by the host CLI's own unit reader
                 units_test.cpp ${PROJECT_SOURCE_DIR}/hostsim/cli/plot/units.cpp
                 LIBS stiffis_ruleformat stiffis_text stiffis_fuzzy PkgConfig::FUZZYLITE)
target_include_directories(ruleformat_test PRIVATE ${PROJECT_SOURCE_DIR}/hostsim/cli)
