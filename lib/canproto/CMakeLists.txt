stiffis_add_core_library(stiffis_canproto crc8.cpp protocol.cpp messages.cpp sample_assembler.cpp)
