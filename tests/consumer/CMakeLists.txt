# stiffis as another project sees it (issue 10):
#   consumer_install           cmake --install into an empty prefix; the tree is checked (headers
#                              only from include/, package, libraries, programs, data) and listed
#   consumer_find_package      an outside project, find_package(stiffis COMPONENTS fuzzy
#                              stiffness), builds and checks one posture with the installed rules
#   consumer_components        which find_package(stiffis ...) requests load and which fail
#   consumer_add_subdirectory  the same outside project on the source tree, as a sub-project
#   consumer_libraries_only    stiffis top level without tests or programs: configured, and its
#                              package config and export files checked (no second build)
# They test the build system, not memory: the sanitizer build (whose static libraries would need
# the sanitizer runtime in the outside project too) skips them; the release build runs them.
if(STIFFIS_SANITIZE)
  return()
endif()

set(work ${CMAKE_CURRENT_BINARY_DIR})
set(prefix ${work}/prefix)
set(project ${CMAKE_CURRENT_SOURCE_DIR}/project)
# The outside builds use this build's compiler, generator and configuration, and its compiler
# launcher: the add_subdirectory build compiles fuzzy, ruleformat, kinematics and stiffness
# itself (without -Werror, so not from the main build's cache entries), and with ccache that is
# cache hits after its first run.
set(configure_args -G ${CMAKE_GENERATOR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE})
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND configure_args -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
set(find_args ${configure_args} -DCMAKE_PREFIX_PATH=${prefix})
list(JOIN find_args "|" find_args)
list(JOIN configure_args "|" configure_args)

if(STIFFIS_INSTALL)
  # What the install must hold, stated here rather than taken from cmake/install.cmake, so that
  # a component, header or file the install rules lose shows up as missing.
  set(components scalar fuzzy ruleformat kinematics stiffness planner canproto cycle node text)
  set(roots "")
  set(files ${CMAKE_INSTALL_LIBDIR}/cmake/stiffis/stiffisConfig.cmake
      ${CMAKE_INSTALL_LIBDIR}/cmake/stiffis/stiffisConfigVersion.cmake
      ${CMAKE_INSTALL_DATADIR}/stiffis/rules/ur5e_stability.fcl
      ${CMAKE_INSTALL_DATADIR}/stiffis/rules/ur5e_stability.fis
      ${CMAKE_INSTALL_DATADIR}/stiffis/rules/robots/ur5e.robot
      ${CMAKE_INSTALL_DATADIR}/stiffis/stiffis.dbc
      ${CMAKE_INSTALL_SYSCONFDIR}/stiffis/stiffis.conf)
  foreach(component IN LISTS components)
    if(EXISTS ${PROJECT_SOURCE_DIR}/lib/${component}/CMakeLists.txt)
      list(APPEND roots ${PROJECT_SOURCE_DIR}/lib/${component}/include)
      list(APPEND files ${CMAKE_INSTALL_LIBDIR}/cmake/stiffis/stiffis-${component}-targets.cmake
           ${CMAKE_INSTALL_LIBDIR}/libstiffis_${component}.a)
    endif()
  endforeach()
  if(TARGET stiffis::transport_socketcan)
    list(APPEND roots ${PROJECT_SOURCE_DIR}/firmware/transport/include)
    list(APPEND files
         ${CMAKE_INSTALL_LIBDIR}/cmake/stiffis/stiffis-transport_socketcan-targets.cmake)
  endif()
  set(runs "")
  foreach(program stiffis stiffis-hostsim stiffis-firmware)
    if(TARGET ${program})
      list(APPEND files ${CMAKE_INSTALL_BINDIR}/${program})
    endif()
  endforeach()
  if(TARGET stiffis-firmware)
    list(APPEND runs "${CMAKE_INSTALL_BINDIR}/stiffis-firmware|--check|--config|@PREFIX@/${CMAKE_INSTALL_SYSCONFDIR}/stiffis/stiffis.conf")
  endif()
  if(TARGET stiffis)
    list(APPEND runs "${CMAKE_INSTALL_BINDIR}/stiffis|check|@PREFIX@/${CMAKE_INSTALL_DATADIR}/stiffis/rules/ur5e_stability.fcl")
  endif()
  file(WRITE ${work}/expect.cmake
       "set(INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR})\n"
       "set(EXPECTED_HEADER_ROOTS ${roots})\n"
       "set(EXPECTED_FILES ${files})\n"
       "set(EXPECTED_RUNS \"${runs}\")\n")

  add_test(NAME consumer_install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                   -DEXPECT=${work}/expect.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/install_tree.cmake)
  set_tests_properties(consumer_install PROPERTIES FIXTURES_SETUP stiffis_installed
                       LABELS consumer TIMEOUT 120)

  add_test(NAME consumer_find_package
           COMMAND ${CMAKE_COMMAND} -DMODE=find_package -DPROJECT=${project}
                   -DWORK=${work}/find_package "-DCONFIGURE_ARGS=${find_args}"
                   -DRULES=${prefix}/${CMAKE_INSTALL_DATADIR}/stiffis/rules/ur5e_stability.fcl
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
  add_test(NAME consumer_components
           COMMAND ${CMAKE_COMMAND} -DPROJECT=${project} -DWORK=${work}/components
                   "-DCONFIGURE_ARGS=${find_args}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/components.cmake)
  set_tests_properties(consumer_find_package consumer_components PROPERTIES
                       FIXTURES_REQUIRED stiffis_installed LABELS consumer TIMEOUT 300)
endif()

add_test(NAME consumer_add_subdirectory
         COMMAND ${CMAKE_COMMAND} -DMODE=add_subdirectory -DPROJECT=${project}
                 -DWORK=${work}/add_subdirectory
                 "-DCONFIGURE_ARGS=${configure_args}" -DSTIFFIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DRULES=${PROJECT_SOURCE_DIR}/rules/ur5e_stability.fcl
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/build_consumer.cmake)
set_tests_properties(consumer_add_subdirectory PROPERTIES LABELS consumer TIMEOUT 600)

add_test(NAME consumer_libraries_only
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${work}/libraries_only
                 "-DCONFIGURE_ARGS=${configure_args}"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/libraries_only.cmake)
set_tests_properties(consumer_libraries_only PROPERTIES LABELS consumer TIMEOUT 120)

# A translation unit compiled with the other scalar than this build's archives does not link
# (undefined stiffis_scalar_is_<other>); with the archives' own scalar it links and runs.
if(STIFFIS_SCALAR STREQUAL "double")
  set(_other_scalar float)
else()
  set(_other_scalar double)
endif()
add_test(NAME consumer_scalar_mismatch
         COMMAND bash -c [=[set -u; cxx=$0 src=$1 lib=$2 inc=$3 own=$4 other=$5 out=$6
                           "$cxx" -std=c++20 -DSTIFFIS_SCALAR="$own" -I"$inc" "$src" "$lib" -o "$out" &&
                           "$out" || { echo "the archives' own scalar ($own) does not link"; exit 1; }
                           log=$("$cxx" -std=c++20 -DSTIFFIS_SCALAR="$other" -I"$inc" "$src" "$lib"                                  -o "$out.other" 2>&1) && { echo "$other linked"; exit 1; }
                           echo "$log"; grep -q "stiffis_scalar_is_$other" <<<"$log"]=]
                 ${CMAKE_CXX_COMPILER} ${CMAKE_CURRENT_SOURCE_DIR}/scalar_mismatch.cpp
                 $<TARGET_FILE:stiffis_scalar> ${PROJECT_SOURCE_DIR}/lib/scalar/include
                 ${STIFFIS_SCALAR} ${_other_scalar} ${work}/scalar_mismatch)
set_tests_properties(consumer_scalar_mismatch PROPERTIES LABELS consumer TIMEOUT 60)

# Label native-only (the cross presets leave it out): these check the CMake package, which is
# the same for every target, and they run the installed programs and the outside project's
# program directly, which a host cannot do with target binaries.
if(CMAKE_CROSSCOMPILING)
  get_directory_property(_consumer_tests TESTS)
  set_tests_properties(${_consumer_tests} PROPERTIES LABELS "consumer;native-only")
endif()
