# Strict warnings for the project's own targets only (never for Eigen, GoogleTest or the anchors,
# which come in as system headers). `stiffis_warnings` is linked PRIVATE by every project target.
# -Werror only where STIFFIS_WERROR asks for it (the default when stiffis is the top-level
# project): a consumer's newer compiler may warn where ours does not, and that must not stop
# their build.
add_library(stiffis_warnings INTERFACE)
target_compile_options(stiffis_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wnull-dereference
  $<$<BOOL:${STIFFIS_WERROR}>:-Werror>)

# The portable core (lib/) is built without exceptions or RTTI so that it can move to a
# microcontroller toolchain; tests/portability checks its symbols for OS calls and iostreams.
add_library(stiffis_core_flags INTERFACE)
target_compile_options(stiffis_core_flags INTERFACE -fno-exceptions -fno-rtti)
target_link_libraries(stiffis_core_flags INTERFACE stiffis_warnings)

# stiffis_add_core_library(MODULE SOURCES...): the static library stiffis_MODULE, also known as
# stiffis::MODULE. Its contract is lib/MODULE/include/stiffis/MODULE/ (included as
# <stiffis/MODULE/x.h>); everything in lib/MODULE/src/ is private to it. Per-module include roots
# mean a module can only include another's headers if it links that module.
function(stiffis_add_core_library module)
  set(target stiffis_${module})
  add_library(${target} STATIC ${ARGN})
  add_library(stiffis::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  # The public headers are C++20: say so on the target, so that an installed or add_subdirectory
  # consumer compiles them as C++20 whatever its own CMAKE_CXX_STANDARD.
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:stiffis_core_flags>)
  # Every module computes in stiffis::Scalar: its STIFFIS_SCALAR definition is PUBLIC through
  # this link, so no consumer compiles these headers with another scalar than the archive's.
  if(NOT module STREQUAL "scalar")
    target_link_libraries(${target} PUBLIC stiffis_scalar)
  endif()
endfunction()
