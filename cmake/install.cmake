# Install rules: the libraries as the CMake package `stiffis` with one component per library,
# their public headers, the programs and the files they run with. Included last by the
# top-level CMakeLists, when every target exists.
#
#   <prefix>/include/stiffis/<module>/*.h         public headers (only lib/<m>/include/ trees)
#   <prefix>/lib/libstiffis_<module>.a            the libraries
#   <prefix>/lib/cmake/stiffis/                   stiffisConfig.cmake, version file, targets
#   <prefix>/bin/                                 stiffis, stiffis-hostsim, stiffis-firmware
#   <prefix>/share/stiffis/rules/                 the shipped rule files and robots/*.robot
#   <prefix>/share/stiffis/stiffis.dbc            the CAN database
#   <prefix>/etc/stiffis/stiffis.conf             the firmware's documented configuration
#
# Install components: `runtime` (programs, rules, DBC), `development` (libraries, headers,
# package), `config` (stiffis.conf for this prefix). cmake/packaging.cmake builds the .deb from
# `runtime` and its own `deb` component (the service and the files under /etc and /lib).
include(CMakePackageConfigHelpers)

# Components, by export name. A library that does not exist in this tree (node before it is
# written, transport_socketcan off Linux) is left out; the installed package then lists only
# what it has, and asking it for the rest fails with that list.
set(STIFFIS_COMPONENTS scalar fuzzy ruleformat kinematics stiffness planner canproto cycle node text
                       transport_socketcan)
set(STIFFIS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/stiffis)

# stiffis_component_links(TARGET COMPONENTS_OUT PACKAGES_OUT): the stiffis components and the
# external packages that TARGET's link interface names. For a static library that includes its
# PRIVATE links ($<LINK_ONLY:...>): the consumer links them too. $<BUILD_INTERFACE:...> items
# (warning and core flags) never reach the installed package and are skipped.
function(stiffis_component_links target components_out packages_out)
  set(components "")
  set(packages "")
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  if(NOT links)
    set(links "")
  endif()
  foreach(item IN LISTS links)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
    if(item MATCHES "^\\$<BUILD_INTERFACE:")
      continue()
    endif()
    if(item MATCHES "^\\$<")
      message(FATAL_ERROR "${target} links '${item}': install.cmake does not know how to export it")
    endif()
    if(TARGET ${item})
      get_target_property(imported ${item} IMPORTED)
    elseif(item MATCHES "::")
      # An imported target found in another directory (Eigen3::Eigen in lib/kinematics): not
      # visible here, but a `::` name is always a target.
      set(imported TRUE)
    else()
      continue()  # a plain library name or linker flag: the exported file carries it as is
    endif()
    if(imported)
      string(REGEX REPLACE "::.*$" "" namespace "${item}")
      if(NOT DEFINED STIFFIS_PACKAGE_FOR_${namespace})
        message(FATAL_ERROR "${target} links ${item}: add STIFFIS_PACKAGE_FOR_${namespace} to "
                            "cmake/dependencies.cmake so the installed package finds it")
      endif()
      list(APPEND packages ${namespace})
      continue()
    endif()
    get_target_property(real ${item} ALIASED_TARGET)
    if(NOT real)
      set(real ${item})
    endif()
    get_target_property(export_name ${real} EXPORT_NAME)
    if(NOT export_name OR NOT export_name IN_LIST STIFFIS_COMPONENTS)
      message(FATAL_ERROR "${target} links ${item}, which is not an installed component "
                          "(${STIFFIS_COMPONENTS}): link it as $<BUILD_INTERFACE:${item}> or "
                          "make it a component")
    endif()
    list(APPEND components ${export_name})
  endforeach()
  list(REMOVE_DUPLICATES components)
  list(REMOVE_DUPLICATES packages)
  set(${components_out} "${components}" PARENT_SCOPE)
  set(${packages_out} "${packages}" PARENT_SCOPE)
endfunction()

# The components that exist, their links, and an order in which every component comes after the
# ones it links (the generated targets files check that those already exist when loaded).
set(_present "")
foreach(component IN LISTS STIFFIS_COMPONENTS)
  if(TARGET stiffis::${component})
    list(APPEND _present ${component})
    get_target_property(_target_${component} stiffis::${component} ALIASED_TARGET)
    stiffis_component_links(${_target_${component}} _requires_${component} _packages_${component})
  endif()
endforeach()
set(_ordered "")
set(_pending ${_present})
while(_pending)
  set(_progress FALSE)
  foreach(component IN LISTS _pending)
    set(_ready TRUE)
    foreach(required IN LISTS _requires_${component})
      if(NOT required IN_LIST _ordered)
        set(_ready FALSE)
      endif()
    endforeach()
    if(_ready)
      list(APPEND _ordered ${component})
      list(REMOVE_ITEM _pending ${component})
      set(_progress TRUE)
    endif()
  endforeach()
  if(NOT _progress)
    message(FATAL_ERROR "stiffis components link each other in a cycle or link a missing one: "
                        "${_pending}")
  endif()
endwhile()

# Per component: the library in its own export set (so find_package loads only what it is asked
# for), its include/ tree (never src/), and a line of the table stiffisConfig.cmake reads.
set(STIFFIS_COMPONENT_TABLE "set(stiffis_AVAILABLE_COMPONENTS ${_ordered})\n")
set(_packages_used "")
foreach(component IN LISTS _ordered)
  set(target ${_target_${component}})
  install(TARGETS ${target} EXPORT stiffis-${component}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT development)
  install(EXPORT stiffis-${component} NAMESPACE stiffis:: FILE stiffis-${component}-targets.cmake
          DESTINATION ${STIFFIS_CMAKE_DIR} COMPONENT development)
  get_target_property(source_dir ${target} SOURCE_DIR)
  if(NOT IS_DIRECTORY ${source_dir}/include/stiffis)
    message(FATAL_ERROR "stiffis::${component}: no public headers in ${source_dir}/include/stiffis")
  endif()
  install(DIRECTORY ${source_dir}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT development FILES_MATCHING PATTERN "*.h")
  string(APPEND STIFFIS_COMPONENT_TABLE
         "set(_stiffis_requires_${component} ${_requires_${component}})\n"
         "set(_stiffis_packages_${component} ${_packages_${component}})\n")
  list(APPEND _packages_used ${_packages_${component}})
endforeach()
list(REMOVE_DUPLICATES _packages_used)
foreach(namespace IN LISTS _packages_used)
  string(APPEND STIFFIS_COMPONENT_TABLE
         "set(_stiffis_find_${namespace} ${STIFFIS_PACKAGE_FOR_${namespace}})\n")
endforeach()

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/stiffisConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/stiffisConfig.cmake
                              INSTALL_DESTINATION ${STIFFIS_CMAKE_DIR})
# SameMinorVersion: before 1.0 a minor release may change the API (0.1 -> 0.2 did: the headers
# moved under stiffis/), so 0.1.x accepts a request for 0.1 but not one for 0.2 or 0.0.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/stiffisConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/stiffisConfig.cmake
              ${PROJECT_BINARY_DIR}/package/stiffisConfigVersion.cmake
        DESTINATION ${STIFFIS_CMAKE_DIR} COMPONENT development)

# Programs and the files they run with.
foreach(program stiffis stiffis-hostsim stiffis-firmware)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
  endif()
endforeach()
set(STIFFIS_DATA_DIR ${CMAKE_INSTALL_DATADIR}/stiffis)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/rules/ DESTINATION ${STIFFIS_DATA_DIR}/rules
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/lib/canproto/stiffis.dbc DESTINATION ${STIFFIS_DATA_DIR}
        COMPONENT runtime)

# stiffis_write_installed_config(FILE RULES_DIR [INTERFACE NAME]): writes firmware/stiffis.conf
# to FILE with its `rule_file` (and the commented `robot_file`) moved from the source tree's
# ../rules/ to RULES_DIR, and with `can_interface = NAME` if given.
function(stiffis_write_installed_config file rules_dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "INTERFACE" "")
  set(source ${PROJECT_SOURCE_DIR}/firmware/stiffis.conf)
  file(READ ${source} conf)
  string(REGEX REPLACE "\n(#? *(rule|robot)_file = )\\.\\./rules/" "\n\\1${rules_dir}/"
         installed "${conf}")
  if(installed STREQUAL conf OR installed MATCHES "\n[^#\n]*\\.\\./rules/")
    message(FATAL_ERROR "firmware/stiffis.conf: expected `rule_file = ../rules/...`, which the "
                        "installed copy points at ${rules_dir}")
  endif()
  if(DEFINED arg_INTERFACE)
    if(NOT installed MATCHES "\ncan_interface = ")
      message(FATAL_ERROR "firmware/stiffis.conf: no `can_interface = ...` line to set")
    endif()
    string(REGEX REPLACE "\ncan_interface = [^\n]*" "\ncan_interface = ${arg_INTERFACE}"
           installed "${installed}")
  endif()
  file(WRITE ${file} "${installed}")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
endfunction()

# The shipped configuration names its rule file relative to itself (../rules/ in the source
# tree). Installed, the rules are in share/stiffis/rules: point it there, relative again, so the
# installed tree works under any --prefix or DESTDIR.
# A packager's absolute -DCMAKE_INSTALL_SYSCONFDIR=/etc is honoured as it stands.
set(_conf_dir ${CMAKE_INSTALL_SYSCONFDIR}/stiffis)
if(IS_ABSOLUTE "${CMAKE_INSTALL_SYSCONFDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}")
  file(RELATIVE_PATH _rules_from_conf ${CMAKE_INSTALL_FULL_SYSCONFDIR}/stiffis
       ${CMAKE_INSTALL_FULL_DATADIR}/stiffis/rules)
else()
  file(RELATIVE_PATH _rules_from_conf /prefix/${_conf_dir} /prefix/${STIFFIS_DATA_DIR}/rules)
endif()
stiffis_write_installed_config(${PROJECT_BINARY_DIR}/package/stiffis.conf ${_rules_from_conf})
install(FILES ${PROJECT_BINARY_DIR}/package/stiffis.conf DESTINATION ${_conf_dir}
        COMPONENT config)
