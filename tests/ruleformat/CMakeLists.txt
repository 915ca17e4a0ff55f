# Rule file formats: readers, writers, the shipped files, the malformed corpus, fuzzylite.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FUZZYLITE REQUIRED IMPORTED_TARGET fuzzylite)

stiffis_add_test(ruleformat_fcl_test fcl_test.cpp LIBS stiffis_ruleformat)
stiffis_add_test(ruleformat_fis_test fis_test.cpp LIBS stiffis_ruleformat)
stiffis_add_test(ruleformat_malformed_test malformed_test.cpp LIBS stiffis_ruleformat)
stiffis_add_test(ruleformat_fuzzylite_test fuzzylite_test.cpp LIBS stiffis_ruleformat
                 PkgConfig::FUZZYLITE)
stiffis_add_test(ruleformat_property_test property_test.cpp LIBS stiffis_ruleformat)
