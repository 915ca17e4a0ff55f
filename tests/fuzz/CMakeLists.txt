# libFuzzer targets (preset `fuzz`, clang). Each fuzz_NAME.cpp becomes build-fuzz/bin/fuzz_NAME;
# tests/run runs every one for FUZZ_SECONDS with tests/fuzz/seeds/NAME as seed corpus.
file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${fuzz_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE stiffis_warnings stiffis_fuzzy stiffis_ruleformat stiffis_text
                        stiffis_canproto stiffis_node)
endforeach()
