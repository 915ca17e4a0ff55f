stiffis_add_core_library(canproto
  src/crc8.cpp
  src/protocol.cpp
  src/messages.cpp
)
