# Linux side of the product: the SocketCAN transport (a library, exported as
# stiffis::transport_socketcan) and, with STIFFIS_PROGRAMS, the real-time loop
# (`stiffis-firmware`) and the host file I/O it shares with hostsim/.
add_subdirectory(transport)
if(STIFFIS_PROGRAMS)
  add_subdirectory(hostio)
  add_subdirectory(loop)
endif()
