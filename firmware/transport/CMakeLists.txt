# SocketCAN transport (Linux) and the candump log format, included as <stiffis/transport/...>.
add_library(stiffis_transport STATIC src/can_socket.cpp src/candump_log.cpp)
add_library(stiffis::transport_socketcan ALIAS stiffis_transport)
set_target_properties(stiffis_transport PROPERTIES EXPORT_NAME transport_socketcan)
target_include_directories(stiffis_transport
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(stiffis_transport PUBLIC stiffis_canproto PRIVATE $<BUILD_INTERFACE:stiffis_warnings>)
