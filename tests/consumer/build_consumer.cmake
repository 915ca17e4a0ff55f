# cmake -P build_consumer.cmake -DMODE=find_package|add_subdirectory -DPROJECT=... -DWORK=...
#   -DCONFIGURE_ARGS=a|b|... -DRULES=file.fcl [-DSTIFFIS_SOURCE_DIR=...]
# Configures tests/consumer/project afresh in WORK (`--fresh`: no cached option or package
# survives from a previous run, but the objects do, so an unchanged stiffis is not compiled
# again), builds it and runs its posture_check on RULES; any step failing fails the test with
# that step's output. As a
# sub-project (STIFFIS_SOURCE_DIR given), stiffis's own sources must have compiled with its
# warnings but without -Werror.
cmake_minimum_required(VERSION 3.25)  # IN_LIST, and the policies of the project
string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")

set(STEP_PREFIX "${MODE} consumer")
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)

if(STIFFIS_SOURCE_DIR)
  list(APPEND configure_args -DSTIFFIS_SOURCE_DIR=${STIFFIS_SOURCE_DIR}
       -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
endif()
run_step(configure ${CMAKE_COMMAND} --fresh -S ${PROJECT} -B ${WORK} -DSTIFFIS_CONSUMER_MODE=${MODE}
         ${configure_args})
run_step(build ${CMAKE_COMMAND} --build ${WORK})

if(STIFFIS_SOURCE_DIR)
  file(READ ${WORK}/compile_commands.json commands)
  string(JSON count LENGTH "${commands}")
  math(EXPR last "${count} - 1")
  set(stiffis_units 0)
  foreach(i RANGE ${last})
    string(JSON file GET "${commands}" ${i} file)
    string(JSON command GET "${commands}" ${i} command)
    if(file MATCHES "^${STIFFIS_SOURCE_DIR}/" AND NOT file MATCHES "/tests/consumer/")
      math(EXPR stiffis_units "${stiffis_units} + 1")
      if(command MATCHES "-Werror" OR NOT command MATCHES "-Wconversion")
        message(FATAL_ERROR "${file} compiled with -Werror or without the project's warnings "
                            "in a sub-project build:\n${command}")
      endif()
    endif()
  endforeach()
  if(stiffis_units EQUAL 0)
    message(FATAL_ERROR "no stiffis source in ${WORK}/compile_commands.json")
  endif()
  message("${MODE} consumer: ${stiffis_units} stiffis sources compiled with warnings, no -Werror")
endif()
run_step("posture_check ${RULES}" ${WORK}/posture_check ${RULES})
message("${step_output}")
