# One binary for the double engine's tests (one unity unit: tests/CMakeLists.txt); the float
# engine's test is a binary of its own, below, since its Scalar differs.
# Differential test against fuzzylite 6.0 (Debian libfuzzylite-dev); its headers are not ours.
# The anchor is required: without it the configure stops rather than drop the comparison.
find_library(STIFFIS_FUZZYLITE_LIB fuzzylite)
find_path(STIFFIS_FUZZYLITE_INCLUDE fl/Headers.h)
if(NOT STIFFIS_FUZZYLITE_LIB OR NOT STIFFIS_FUZZYLITE_INCLUDE)
  message(FATAL_ERROR "fuzzylite not found (library: ${STIFFIS_FUZZYLITE_LIB}, fl/Headers.h: "
                      "${STIFFIS_FUZZYLITE_INCLUDE}): the differential tests need it "
                      "(apt-get install libfuzzylite-dev, or .ci/deps test)")
endif()
# The golden test against Octave's fuzzy-logic-toolkit 0.4.6 reads its systems with the
# rule-file reader (ruleformat); the goldens are committed (tests/fuzzy/octave/regenerate
# rewrites them where Octave is installed; CI does not need it).
stiffis_add_test(fuzzy_test membership_test.cpp engine_test.cpp validate_test.cpp
                 differential_test.cpp property_test.cpp closed_form_test.cpp
                 octave_golden_test.cpp
                 LIBS stiffis_fuzzy stiffis_ruleformat stiffis_text ${STIFFIS_FUZZYLITE_LIB})
target_include_directories(fuzzy_test SYSTEM PRIVATE ${STIFFIS_FUZZYLITE_INCLUDE})
target_compile_definitions(fuzzy_test
                           PRIVATE STIFFIS_OCTAVE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/octave/goldens")

# The engine compiled with Scalar = float (a separate copy of the library, never mixed with the
# double one): proves the single-precision build compiles warning-free and works.
stiffis_float_variant(fuzzy LINKS stiffis_scalar_float)
stiffis_add_test(fuzzy_float_test float_test.cpp LIBS stiffis_fuzzy_float)
