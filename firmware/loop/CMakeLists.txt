# The real-time loop of `stiffis-firmware`: config, RT set-up, signals, log ring, the RX cycle,
# the supervision thread and hot reload. Everything but main() is a library so that the tests
# can run the real loop body.
find_package(Threads REQUIRED)
add_library(stiffis_loop STATIC
  config.cpp
  realtime.cpp
  log_ring.cpp
)
target_include_directories(stiffis_loop PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(stiffis_loop PUBLIC stiffis_cycle Threads::Threads PRIVATE stiffis_warnings)
