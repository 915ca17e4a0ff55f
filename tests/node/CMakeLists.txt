# The portable node: the sample assembler's sequence rules, the answer's wire mapping and
# zero-heap per-frame path, and the receive cycle and supervision driven through fakes of the
# interfaces (clock, frame sink, log, rule source). The real SocketCAN driver is tested over
# vcan in tests/firmware.
stiffis_add_test(node_test assembler_test.cpp answer_test.cpp advice_test.cpp node_test.cpp
                 supervisor_test.cpp
                 LIBS stiffis_node stiffis_ruleformat)
