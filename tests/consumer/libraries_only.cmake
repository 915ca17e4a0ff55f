# cmake -P libraries_only.cmake -DSOURCE_DIR=... -DWORK=... -DCONFIGURE_ARGS=a|b|...
#   -DPROJECT=... -DRULES=...
# A packager's build: stiffis as the top-level project with neither tests nor programs (so none
# of their packages is looked for), built, installed into WORK/prefix and used by the outside
# project. The installed package must not depend on what only the tests find (Eigen is found
# at the top level for them: a package that leaned on that would lose its Eigen dependency).
cmake_minimum_required(VERSION 3.25)
set(STEP_PREFIX "libraries-only install")
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
file(REMOVE_RECURSE ${WORK}/prefix)
string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")

# --fresh: options and packages as on a first configure; objects of an earlier run are kept.
run_step(configure ${CMAKE_COMMAND} --fresh -S ${SOURCE_DIR} -B ${WORK}/build -DSTIFFIS_TESTS=OFF
         -DSTIFFIS_PROGRAMS=OFF ${configure_args})
if(step_output MATCHES "Found (GTest|PNG|PkgConfig|benchmark)")
  message(FATAL_ERROR "${STEP_PREFIX}: a test or program package was looked for:\n${step_output}")
endif()
run_step(build ${CMAKE_COMMAND} --build ${WORK}/build)
run_step(install ${CMAKE_COMMAND} --install ${WORK}/build --prefix ${WORK}/prefix)
if(EXISTS ${WORK}/prefix/bin)
  message(FATAL_ERROR "${STEP_PREFIX}: programs installed with STIFFIS_PROGRAMS=OFF")
endif()
run_step("find_package consumer" ${CMAKE_COMMAND} -DMODE=find_package -DPROJECT=${PROJECT}
         -DWORK=${WORK}/consumer "-DCONFIGURE_ARGS=${CONFIGURE_ARGS}|-DCMAKE_PREFIX_PATH=${WORK}/prefix"
         -DRULES=${RULES} -P ${CMAKE_CURRENT_LIST_DIR}/build_consumer.cmake)
message("${step_output}")
