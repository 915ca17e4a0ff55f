# cmake -P libraries_only.cmake -DSOURCE_DIR=... -DWORK=... -DCONFIGURE_ARGS=a|b|...
# A packager's configuration: stiffis as the top-level project with neither tests nor programs.
# None of their packages may be looked for, no program may be built or installed, and the
# package that would be installed must still carry every dependency of its components: Eigen is
# found at the top level only for the tests, so a package that leaned on that lost it (a bug
# seen once, after `hostsim/demo` reconfigured with tests off).
#
# Configure only: the package config and the export files are written at generate time, so the
# bug shows there without compiling the libraries again (consumer_find_package already builds,
# installs and runs a consumer of this build's package). It is configured with the non-default
# STIFFIS_SCALAR=float, which the package must carry to its consumers.
cmake_minimum_required(VERSION 3.25)
set(STEP_PREFIX "libraries-only configuration")
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
string(REPLACE "|" ";" configure_args "${CONFIGURE_ARGS}")

run_step(configure ${CMAKE_COMMAND} --fresh -S ${SOURCE_DIR} -B ${WORK}/build -DSTIFFIS_TESTS=OFF
         -DSTIFFIS_PROGRAMS=OFF -DSTIFFIS_SCALAR=float ${configure_args})
if(step_output MATCHES "Found (GTest|PNG|PkgConfig|benchmark)")
  message(FATAL_ERROR "${STEP_PREFIX}: a test or program package was looked for:\n${step_output}")
endif()

run_step("target list" ${CMAKE_COMMAND} --build ${WORK}/build --target help)
foreach(program stiffis-firmware stiffis-hostsim stiffis)
  if(step_output MATCHES "(^|[ \n:])${program}([:\n ]|$)")
    message(FATAL_ERROR "${STEP_PREFIX}: program target ${program} exists with "
                        "STIFFIS_PROGRAMS=OFF")
  endif()
endforeach()

# The component table of the package config: kinematics and stiffness need Eigen3.
set(config ${WORK}/build/package/stiffisConfig.cmake)
if(NOT EXISTS ${config})
  message(FATAL_ERROR "${STEP_PREFIX}: no package config at ${config}")
endif()
file(READ ${config} config_text)
foreach(component kinematics stiffness)
  if(NOT config_text MATCHES "set\\(_stiffis_packages_${component} [^)]*Eigen3")
    message(FATAL_ERROR "${STEP_PREFIX}: the package config does not find Eigen3 for "
                        "${component}:\n${config_text}")
  endif()
endforeach()

# expect_export(COMPONENT PROPERTY ITEM): the targets file CMake generated for COMPONENT sets
# PROPERTY to a list that holds ITEM (a target, not a bare name; a definition).
function(expect_export component property item)
  file(GLOB_RECURSE exports ${WORK}/build/CMakeFiles/Export/*/stiffis-${component}-targets.cmake)
  if(NOT exports)
    message(FATAL_ERROR "${STEP_PREFIX}: no generated stiffis-${component}-targets.cmake")
  endif()
  list(GET exports 0 export_file)
  file(READ ${export_file} export_text)
  if(NOT export_text MATCHES "${property} \"[^\"]*${item}")
    message(FATAL_ERROR "${STEP_PREFIX}: stiffis::${component} has no ${item} in its ${property} "
                        "in ${export_file}")
  endif()
endfunction()

# kinematics links Eigen's target and the scalar's; the scalar carries its PUBLIC definition.
expect_export(kinematics INTERFACE_LINK_LIBRARIES Eigen3::Eigen)
expect_export(kinematics INTERFACE_LINK_LIBRARIES stiffis::scalar)
expect_export(scalar INTERFACE_COMPILE_DEFINITIONS STIFFIS_SCALAR=float)
if(NOT config_text MATCHES "set\\(stiffis_SCALAR float\\)")
  message(FATAL_ERROR "${STEP_PREFIX}: the package config does not set stiffis_SCALAR float")
endif()
message("${STEP_PREFIX}: no test or program package, no program target, Eigen3 carried by "
        "kinematics and stiffness, STIFFIS_SCALAR=float by stiffis::scalar")
