# The portable cycle: latency histogram, rule binding and the pipeline against the kernel and
# engine called directly.
stiffis_add_test(cycle_test latency_histogram_test.cpp pipeline_test.cpp
                 LIBS stiffis_cycle stiffis_ruleformat stiffis_text)
# The histogram as the mcu presets build it (STIFFIS_LATENCY_RANGE_BITS=24, 32-bit buckets): the
# same tests on a copy of its source, so that the host's libraries keep the default range.
add_executable(cycle_histogram_range24_test latency_histogram_test.cpp
               ${PROJECT_SOURCE_DIR}/lib/cycle/src/latency_histogram.cpp)
target_compile_definitions(cycle_histogram_range24_test PRIVATE STIFFIS_LATENCY_RANGE_BITS=24
                                                           STIFFIS_LATENCY_BUCKET_BITS=32)
target_include_directories(cycle_histogram_range24_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/lib/cycle/include)
target_link_libraries(cycle_histogram_range24_test PRIVATE
                      "$<LINK_LIBRARY:WHOLE_ARCHIVE,stiffis_test_support>" stiffis_test_main
                      GTest::gtest stiffis_warnings)
gtest_discover_tests(cycle_histogram_range24_test TEST_PREFIX range24. DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS unit)
