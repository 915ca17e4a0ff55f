# A project outside stiffis, as an integrator writes it. STIFFIS_CONSUMER_MODE says how it gets
# stiffis:
#   find_package      the installed package (CMAKE_PREFIX_PATH = the install prefix)
#   add_subdirectory  the source tree in STIFFIS_SOURCE_DIR, as a sub-project
#   probe             only find_package(stiffis ${STIFFIS_PROBE_ARGS}): tests/consumer checks
#                     which requests configure and which fail
cmake_minimum_required(VERSION 3.25)
project(stiffis_consumer LANGUAGES CXX)
set(STIFFIS_CONSUMER_MODE find_package CACHE STRING "find_package, add_subdirectory or probe")

if(STIFFIS_CONSUMER_MODE STREQUAL "probe")
  separate_arguments(probe_args UNIX_COMMAND "${STIFFIS_PROBE_ARGS}")
  find_package(stiffis ${probe_args})
  if(NOT stiffis_FOUND)
    message(FATAL_ERROR "find_package(stiffis ${STIFFIS_PROBE_ARGS}): not found")
  endif()
  return()
elseif(STIFFIS_CONSUMER_MODE STREQUAL "find_package")
  find_package(stiffis 0.1 REQUIRED COMPONENTS fuzzy stiffness)
  # Exactly the two components and what they link: stiffness brings kinematics, nothing else.
  if(NOT TARGET stiffis::kinematics)
    message(FATAL_ERROR "stiffis::stiffness came without stiffis::kinematics, which it links")
  endif()
  foreach(other ruleformat canproto cycle node text transport_socketcan)
    if(TARGET stiffis::${other})
      message(FATAL_ERROR "stiffis::${other} was imported, but was not asked for")
    endif()
  endforeach()
  # The rule file reader, asked for on its own (a second find_package adds to the first).
  find_package(stiffis 0.1 REQUIRED COMPONENTS ruleformat)
elseif(STIFFIS_CONSUMER_MODE STREQUAL "add_subdirectory")
  # EXCLUDE_FROM_ALL: only the libraries this project links are built.
  add_subdirectory(${STIFFIS_SOURCE_DIR} stiffis EXCLUDE_FROM_ALL)
  # Not the top-level project: none of stiffis's tests, programs, -Werror or their packages.
  foreach(flag STIFFIS_TESTS STIFFIS_PROGRAMS STIFFIS_WERROR STIFFIS_INSTALL)
    if(${flag})
      message(FATAL_ERROR "${flag} is ON in a sub-project build")
    endif()
  endforeach()
  foreach(target stiffis stiffis-hostsim stiffis-firmware stiffis_test_support)
    if(TARGET ${target})
      message(FATAL_ERROR "the sub-project defined ${target}")
    endif()
  endforeach()
  foreach(found GTest_DIR PNG_PNG_INCLUDE_DIR orocos_kdl_DIR benchmark_DIR)
    if(DEFINED CACHE{${found}})
      message(FATAL_ERROR "the sub-project looked for a test or program package (${found})")
    endif()
  endforeach()
else()
  message(FATAL_ERROR "STIFFIS_CONSUMER_MODE: unknown '${STIFFIS_CONSUMER_MODE}'")
endif()

add_executable(posture_check posture_check.cpp)
target_link_libraries(posture_check PRIVATE stiffis::fuzzy stiffis::ruleformat stiffis::stiffness)
# The consumer's own strict build: stiffis's public headers must compile cleanly in it.
target_compile_options(posture_check PRIVATE -Wall -Wextra -Werror)
