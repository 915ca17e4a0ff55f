# cmake -P components.cmake -DPROJECT=... -DWORK=... -DCONFIGURE_ARGS=a|b|...
# What find_package(stiffis ...) accepts and refuses, against the installed package: each probe
# configures tests/consumer/project in probe mode and must succeed, or fail with its message.
cmake_minimum_required(VERSION 3.25)  # IN_LIST, and the policies of the project
string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")
set(failures "")
set(probe 0)

# probe(ARGS EXTRA_CACHE_ARG EXPECT_REGEX): EXPECT_REGEX empty: must configure; else must fail
# with output matching it.
function(probe args extra expect)
  math(EXPR n "${probe} + 1")
  set(probe ${n} PARENT_SCOPE)
  set(dir ${WORK}/probe-${n})
  file(REMOVE_RECURSE ${dir})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${PROJECT} -B ${dir} -DSTIFFIS_CONSUMER_MODE=probe
                          "-DSTIFFIS_PROBE_ARGS=${args}" ${extra} ${configure_args}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(expect STREQUAL "")
    set(ok FALSE)
    if(rc EQUAL 0)
      set(ok TRUE)
    endif()
  else()
    set(ok FALSE)
    if(NOT rc EQUAL 0 AND out MATCHES "${expect}")
      set(ok TRUE)
    endif()
  endif()
  if(ok)
    message("probe find_package(stiffis ${args}) ${extra}: as expected")
  else()
    if(expect STREQUAL "")
      set(wanted "success")
    else()
      set(wanted "failure matching '${expect}'")
    endif()
    list(APPEND failures "find_package(stiffis ${args}) ${extra}: exit ${rc}, wanted ${wanted}:\n${out}")
    set(failures "${failures}" PARENT_SCOPE)
  endif()
endfunction()

set(no_eigen -DCMAKE_DISABLE_FIND_PACKAGE_Eigen3=ON)
# readme-tests: consumer count:probes 0.1
probe("0.1 REQUIRED" "" "")                                   # everything
# readme-tests: consumer count:probes 0.1
probe("0.1 REQUIRED COMPONENTS fuzzy" "${no_eigen}" "")       # fuzzy needs no Eigen
# readme-tests: consumer count:probes 0.1
probe("0.1 REQUIRED COMPONENTS ruleformat" "${no_eigen}" "")  # nor does its reader
# readme-tests: consumer count:probes 0.1
probe("0.1 REQUIRED COMPONENTS stiffness" "${no_eigen}" "Eigen3")
# readme-tests: consumer count:probes 0.1
probe("0.1 REQUIRED COMPONENTS fuzzy nosuch" "" "stiffis has no component 'nosuch'")
# readme-tests: consumer count:probes 0.1
probe("0.1 COMPONENTS fuzzy OPTIONAL_COMPONENTS nosuch" "" "")
# readme-tests: consumer count:probes 0.2
probe("0.2 REQUIRED COMPONENTS fuzzy" "" "compatible with requested version")
# readme-tests: consumer count:probes 1
probe("1 REQUIRED COMPONENTS fuzzy" "" "compatible with requested version")

if(failures)
  list(JOIN failures "\n" text)
  message(FATAL_ERROR "${text}")
endif()
