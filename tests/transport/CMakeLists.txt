stiffis_add_test(candump_log_test candump_log_test.cpp LIBS stiffis_transport)

# The socket tests need a real CAN bus: built like the others, but registered as ONE CTest test
# that runs the whole binary inside the vcan sandbox (one boot), never on the bare host.
# Not built in the cross builds: their suites leave the vcan tests out (the sandbox's guest is
# x86-64), so the binary would only cost compile CPU.
if(NOT CMAKE_CROSSCOMPILING)
  add_executable(can_socket_vcan_test can_socket_vcan_test.cpp)
  target_link_libraries(can_socket_vcan_test PRIVATE
                        "$<LINK_LIBRARY:WHOLE_ARCHIVE,stiffis_test_support>" stiffis_test_main
                        stiffis_transport stiffis_loop_base GTest::gtest stiffis_warnings)
  stiffis_add_vcan_test(transport_vcan COMMAND $<TARGET_FILE:can_socket_vcan_test> TIMEOUT 300
                        MEMCHECK)
endif()

# The sandbox's own contract (mode choice, exit codes, streams, env, timeout, isolation, clean
# failures, nothing left after SIGKILL). It runs no project binary, so the release build's run
# is the whole test; the sanitizer build does not boot its eight guests again.
if(NOT STIFFIS_SANITIZE)
  add_test(NAME vcan_sandbox
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/vcan_sandbox_test.sh
                   ${PROJECT_SOURCE_DIR}/hostsim/vcan/vcan-sandbox)
  # Serial like every vcan test: its guests would starve a timing test's guest.
  set_tests_properties(vcan_sandbox PROPERTIES LABELS vcan TIMEOUT 600 RUN_SERIAL TRUE)
endif()
