# The docs' command examples, run: what README.md and docs/*.md show is what the binaries print.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
# Release build only: the text is the same in every build, and under the sanitizers the
# examples of `stiffis plan` over the whole raster took 78 of the test's 79 s (the planner's
# code paths run sanitized, at a smaller scale, in cli_plan_test).
if(NOT STIFFIS_SANITIZE)
  add_test(NAME docs_readme_examples
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py
                   ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} README.md docs)
  set_tests_properties(docs_readme_examples PROPERTIES LABELS unit)
endif()
# The test table of docs/testing.md, number by number, against the constants of the tests it
# describes.
add_test(NAME docs_readme_tolerances
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_tolerances.py
                 ${PROJECT_SOURCE_DIR} docs/testing.md)
set_tests_properties(docs_readme_tolerances PROPERTIES LABELS unit)
# Every relative link of README.md and docs/*.md names a file of the repository (and a heading).
add_test(NAME docs_links
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/links.py
                 ${PROJECT_SOURCE_DIR} README.md docs)
set_tests_properties(docs_links PROPERTIES LABELS unit)
