stiffis_add_test(fuzzy_membership_test membership_test.cpp LIBS stiffis_fuzzy)
stiffis_add_test(fuzzy_engine_test engine_test.cpp LIBS stiffis_fuzzy)
stiffis_add_test(fuzzy_validate_test validate_test.cpp LIBS stiffis_fuzzy stiffis_text)

# Differential test against fuzzylite 6.0 (Debian libfuzzylite-dev); its headers are not ours.
# The anchor is required: without it the configure stops rather than drop the comparison.
find_library(STIFFIS_FUZZYLITE_LIB fuzzylite)
find_path(STIFFIS_FUZZYLITE_INCLUDE fl/Headers.h)
if(NOT STIFFIS_FUZZYLITE_LIB OR NOT STIFFIS_FUZZYLITE_INCLUDE)
  message(FATAL_ERROR "fuzzylite not found (library: ${STIFFIS_FUZZYLITE_LIB}, fl/Headers.h: "
                      "${STIFFIS_FUZZYLITE_INCLUDE}): the differential tests need it "
                      "(apt-get install libfuzzylite-dev, or .ci/deps test)")
endif()
stiffis_add_test(fuzzy_differential_test differential_test.cpp LIBS stiffis_fuzzy
                 ${STIFFIS_FUZZYLITE_LIB})
target_include_directories(fuzzy_differential_test SYSTEM PRIVATE ${STIFFIS_FUZZYLITE_INCLUDE})
stiffis_add_test(fuzzy_property_test property_test.cpp LIBS stiffis_fuzzy)
stiffis_add_test(fuzzy_closed_form_test closed_form_test.cpp LIBS stiffis_fuzzy)

# The engine compiled with Scalar = float (a separate copy of the library, never mixed with the
# double one): proves the single-precision build compiles warning-free and works.
stiffis_float_variant(fuzzy LINKS stiffis_scalar_float)
stiffis_add_test(fuzzy_float_test float_test.cpp LIBS stiffis_fuzzy_float)

# Golden test against Octave's fuzzy-logic-toolkit 0.4.6: the goldens are committed
# (tests/fuzzy/octave/regenerate rewrites them where Octave is installed; CI does not need it).
stiffis_add_test(fuzzy_octave_golden_test octave_golden_test.cpp LIBS stiffis_ruleformat)
target_compile_definitions(fuzzy_octave_golden_test
                           PRIVATE STIFFIS_OCTAVE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/octave/goldens")
