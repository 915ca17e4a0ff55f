# Strict warnings for the project's own targets only (never for Eigen, GoogleTest or the anchors,
# which come in as system headers). `stiffis_warnings` is linked PRIVATE by every project target.
add_library(stiffis_warnings INTERFACE)
target_compile_options(stiffis_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference -Werror)

# The portable core (lib/) is built without exceptions or RTTI so that it can move to a
# microcontroller toolchain; tests/portability checks its symbols for OS calls and iostreams.
add_library(stiffis_core_flags INTERFACE)
target_compile_options(stiffis_core_flags INTERFACE -fno-exceptions -fno-rtti)
target_link_libraries(stiffis_core_flags INTERFACE stiffis_warnings)

# stiffis_add_core_library(NAME SOURCES...): a static library in lib/ with the core's flags.
function(stiffis_add_core_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(${name} PRIVATE stiffis_core_flags)
endfunction()
