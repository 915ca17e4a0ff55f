# The firmware's own parts: config parser, statistics, log ring, the loop body (zero heap) and,
# over a real vcan0, the firmware process itself.
stiffis_add_test(firmware_config_test config_test.cpp LIBS stiffis_loop)
