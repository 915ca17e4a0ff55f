# Cross builds (cmake/toolchains/): a host shell cannot exec a target program, and the tests
# run the programs from shells (test scripts, std::system, the docs checker). So each program's
# binary goes to bin/<processor>/ and bin/<name> becomes a script that runs it under
# CMAKE_CROSSCOMPILING_EMULATOR: build-*/bin/<name> runs the same way in every build. ctest
# itself runs test binaries under the emulator; cmake --install installs the target binary.
# Included by the top-level CMakeLists after the programs are defined.
#
# stiffis_shell_program(OUT PROGRAM): what a test hands a shell to run PROGRAM.
function(stiffis_shell_program out program)
  if(CMAKE_CROSSCOMPILING)
    set(${out} ${PROJECT_BINARY_DIR}/bin/${program} PARENT_SCOPE)
  else()
    set(${out} $<TARGET_FILE:${program}> PARENT_SCOPE)
  endif()
endfunction()

if(NOT CMAKE_CROSSCOMPILING)
  return()
endif()
if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  message(FATAL_ERROR "cross build without CMAKE_CROSSCOMPILING_EMULATOR: the tests could not "
                      "run its programs (see cmake/toolchains/)")
endif()
list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " _emulator)
foreach(program stiffis stiffis-hostsim stiffis-firmware)
  if(TARGET ${program})
    set_target_properties(${program} PROPERTIES
                          RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin/${CMAKE_SYSTEM_PROCESSOR})
    file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/bin/${program}
         CONTENT "#!/bin/sh\nexec ${_emulator} '$<TARGET_FILE:${program}>' \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
  endif()
endforeach()
