# SocketCAN transport (Linux) and the candump log format. Includes as "transport/...".
add_library(stiffis_transport STATIC can_socket.cpp candump_log.cpp)
target_include_directories(stiffis_transport PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(stiffis_transport PUBLIC stiffis_canproto PRIVATE stiffis_warnings)
