# Linux side of the product: SocketCAN transport and the real-time loop (`stiffis-firmware`).
add_subdirectory(hostio)
add_subdirectory(transport)
add_subdirectory(loop)
