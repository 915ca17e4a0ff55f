# The portable cycle: latency histogram, rule binding and the pipeline against the kernel and
# engine called directly.
stiffis_add_test(cycle_test latency_histogram_test.cpp pipeline_test.cpp
                 LIBS stiffis_cycle stiffis_ruleformat)
