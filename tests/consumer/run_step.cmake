# run_step(WHAT COMMAND...): runs COMMAND; on failure stops the script with its output, else
# prints "<STEP_PREFIX>: WHAT ok" and leaves the output in step_output.
function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${STEP_PREFIX}: ${what} failed (${rc}):\n${out}")
  endif()
  message("${STEP_PREFIX}: ${what} ok")
  set(step_output "${out}" PARENT_SCOPE)
endfunction()
