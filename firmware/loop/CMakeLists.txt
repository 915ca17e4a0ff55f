# The real-time loop of `stiffis-firmware`. Two libraries so that the tests can run the real
# loop body without a CAN bus:
#   stiffis_loop_base  config file, real-time set-up, Linux clocks, signals, log ring (no
#                      kernel needed)
#   stiffis_loop       rule loading and hand-over, set-up, the summary; the receive cycle and
#                      the supervision are stiffis::node's, driven from here
# and, on top of the SocketCAN transport,
#   stiffis_loop_threads  the two real-time threads on their sockets (realtime_threads.cpp),
#                         shared by the executable and the socket-path zero-heap test
# and the executable (process wiring: firmware.cpp, main.cpp).
find_package(Threads REQUIRED)
add_library(stiffis_loop_base STATIC config.cpp realtime.cpp linux_clock.cpp kernel_time.cpp
            log_ring.cpp signals.cpp)
target_include_directories(stiffis_loop_base PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(stiffis_loop_base PUBLIC stiffis_node Threads::Threads
                      PRIVATE stiffis_hostio stiffis_warnings)

# The cycle needs the kernel, the rule readers and the codec (lib/ is added before firmware/).
# stiffis_text: the messages of a refused rule file, with their numbers.
if(NOT (TARGET stiffis_stiffness AND TARGET stiffis_ruleformat AND TARGET stiffis_node
        AND TARGET stiffis_text))
  message(STATUS "stiffis-firmware: kernel, ruleformat, node or text library missing: loop not built")
  return()
endif()
add_library(stiffis_loop STATIC
  rule_loader.cpp
  rule_exchange.cpp
  setup.cpp
  summary.cpp
)
# The stats structs embed the transport's counters (firmware_stats.h), hence stiffis_transport.
target_link_libraries(stiffis_loop PUBLIC stiffis_loop_base stiffis_node stiffis_ruleformat
                      stiffis_text stiffis_transport PRIVATE stiffis_hostio stiffis_warnings)

if(TARGET stiffis_transport)
  add_library(stiffis_loop_threads STATIC realtime_threads.cpp)
  target_link_libraries(stiffis_loop_threads PUBLIC stiffis_loop stiffis_transport
                        PRIVATE stiffis_warnings)
  add_executable(stiffis-firmware main.cpp firmware.cpp)
  target_link_libraries(stiffis-firmware PRIVATE stiffis_loop_threads stiffis_hostio
                        stiffis_warnings)
endif()
