# cmake -P install_tree.cmake -DBUILD_DIR=... -DPREFIX=... -DEXPECT=expect.cmake
# Installs the build into an empty PREFIX and checks the tree: the public headers are exactly the
# include/ trees of the exported components (no header from a src/ directory, none missing), the
# package, libraries, programs and data files are where the GNU layout puts them, and the
# installed programs run with the installed configuration and rules. Prints the tree.
cmake_minimum_required(VERSION 3.25)  # IN_LIST, and the policies of the project
include(${EXPECT})  # INCLUDEDIR, EXPECTED_HEADER_ROOTS, EXPECTED_FILES, EXPECTED_RUNS

file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                OUTPUT_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${PREFIX} failed: ${rc}")
endif()

file(GLOB_RECURSE installed RELATIVE ${PREFIX} ${PREFIX}/*)
list(SORT installed)
foreach(file IN LISTS installed)
  message("${file}")
endforeach()
set(failures "")

set(want_headers "")
foreach(root IN LISTS EXPECTED_HEADER_ROOTS)
  file(GLOB_RECURSE headers RELATIVE ${root} ${root}/*.h)
  foreach(header IN LISTS headers)
    list(APPEND want_headers ${INCLUDEDIR}/${header})
  endforeach()
endforeach()
set(got_headers "")
foreach(file IN LISTS installed)
  if(file MATCHES "\\.(h|hpp|hh|hxx|inl|ipp)$")
    list(APPEND got_headers ${file})
  endif()
  if(file MATCHES "(^|/)src/" OR file MATCHES "\\.(cpp|cc|cxx)$")
    list(APPEND failures "source-tree file installed: ${file}")
  endif()
endforeach()
foreach(header IN LISTS want_headers)
  if(NOT header IN_LIST got_headers)
    list(APPEND failures "public header not installed: ${header}")
  endif()
endforeach()
foreach(header IN LISTS got_headers)
  if(NOT header IN_LIST want_headers)
    list(APPEND failures "installed header is not in an include/ tree of a component: ${header}")
  endif()
endforeach()
list(LENGTH want_headers header_count)
if(header_count EQUAL 0)
  list(APPEND failures "no public headers expected: EXPECTED_HEADER_ROOTS is empty")
endif()

foreach(file IN LISTS EXPECTED_FILES)
  if(NOT EXISTS ${PREFIX}/${file})
    list(APPEND failures "not installed: ${file}")
  endif()
endforeach()

# The installed programs with the installed files: the firmware's --check loads the
# configuration, the robot and the rule file it names (relative to the configuration).
foreach(run IN LISTS EXPECTED_RUNS)
  string(REPLACE "|" ";" command "${run}")
  list(TRANSFORM command PREPEND ${PREFIX}/ AT 0)
  string(REPLACE "@PREFIX@" ${PREFIX} command "${command}")
  execute_process(COMMAND ${command} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message("${command}: ${out}")
  if(NOT rc EQUAL 0)
    list(APPEND failures "installed program failed (${rc}): ${command}")
  endif()
endforeach()

if(failures)
  list(JOIN failures "\n  " text)
  message(FATAL_ERROR "install tree in ${PREFIX}:\n  ${text}")
endif()
list(LENGTH installed file_count)
message("install tree ok: ${file_count} files, ${header_count} public headers")
