# The firmware's own parts: config parser, the loop body (zero heap), the supervision tick, the
# rule hand-over and, over a real vcan0, the firmware process itself.
if(NOT TARGET stiffis_loop OR NOT TARGET stiffis-firmware)
  message(FATAL_ERROR "tests/firmware: stiffis_loop or stiffis-firmware is not built (firmware/loop)")
endif()
# The config parser, the loop body and KernelTimeMapper on the system's clocks and on scripted
# ones (clock steps either way, slews within the threshold, the re-check period, preempted
# estimates).
stiffis_add_test(firmware_test config_test.cpp loop_test.cpp kernel_time_mapper_test.cpp
                 LIBS stiffis_loop)

# The process itself, without a bus: --check accepts the shipped config and rules; a bad
# config stops it with FILE:LINE and exit 1.
stiffis_shell_program(firmware stiffis-firmware)
add_test(NAME firmware_check_shipped_config
         COMMAND stiffis-firmware --config ${PROJECT_SOURCE_DIR}/firmware/stiffis.conf
                 --check)
add_test(NAME firmware_rejects_bad_config
         COMMAND bash -c [=[f=$(mktemp); printf 'rule_file = x.fcl\npriority = high\n' >"$f";
                            out=$("$0" --config "$f" 2>&1); rc=$?; rm -f "$f"; echo "$out";
                            [ $rc -eq 1 ] && grep -q ":2: error: invalid value 'high' for 'priority'" <<<"$out"]=]
                 ${firmware})
set_tests_properties(firmware_check_shipped_config firmware_rejects_bad_config
                     PROPERTIES LABELS unit)
# On a real vcan: cansend/candump round trip, hot reload good + bad, SIGTERM summary.
stiffis_add_vcan_test(firmware_vcan TIMING
                      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/firmware_vcan_test.sh
                              $<TARGET_FILE:stiffis-firmware> ${PROJECT_SOURCE_DIR}
                      TIMEOUT 300)

# Zero heap over the real socket path: the firmware's own receive and supervision threads on a
# real CAN interface, every fault class on every input ID and a hot reload of other rules from
# text, allocations counted process-wide. One binary, one sandbox boot; not timing-bound.
# Not built in the cross builds, whose suites leave the vcan tests out (tests/transport).
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(firmware_socket_path_heap_test socket_path_heap_test.cpp)
  target_link_libraries(firmware_socket_path_heap_test PRIVATE
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,stiffis_test_support>" stiffis_test_main
                        stiffis_loop_threads GTest::gtest stiffis_warnings stiffis_test_paths)
  stiffis_add_vcan_test(firmware_socket_path_heap
                        COMMAND $<TARGET_FILE:firmware_socket_path_heap_test> TIMEOUT 300)
endif()
