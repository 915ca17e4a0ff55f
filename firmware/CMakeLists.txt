# Linux side of the product: SocketCAN transport and the real-time loop (`stiffis-firmware`).
foreach(component transport loop)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
