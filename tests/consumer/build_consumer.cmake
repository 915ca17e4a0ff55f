# cmake -P build_consumer.cmake -DMODE=find_package|add_subdirectory -DPROJECT=... -DWORK=...
#   -DCONFIGURE_ARGS=a|b|... -DRULES=file.fcl
# Configures and builds tests/consumer/project in a fresh WORK directory, then runs its
# posture_check on RULES; any step failing fails the test with that step's output.
cmake_minimum_required(VERSION 3.25)  # IN_LIST, and the policies of the project
file(REMOVE_RECURSE ${WORK})
string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${MODE} consumer: ${what} failed (${rc}):\n${out}")
  endif()
  message("${MODE} consumer: ${what} ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

run_step(configure ${CMAKE_COMMAND} -S ${PROJECT} -B ${WORK} -DSTIFFIS_CONSUMER_MODE=${MODE}
         ${configure_args})
run_step(build ${CMAKE_COMMAND} --build ${WORK})
run_step("posture_check ${RULES}" ${WORK}/posture_check ${RULES})
message("${step_output}")
