stiffis_add_test(canproto_test crc8_test.cpp codec_test.cpp dbc_test.cpp LIBS stiffis_canproto)
