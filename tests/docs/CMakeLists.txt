# The docs' command examples, run: what README.md shows is what the binaries print.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_readme_examples
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.py
                 ${CMAKE_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR} README.md)
set_tests_properties(docs_readme_examples PROPERTIES LABELS unit)
# The README's test table, number by number, against the constants of the tests it describes.
add_test(NAME docs_readme_tolerances
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_tolerances.py
                 ${PROJECT_SOURCE_DIR} README.md)
set_tests_properties(docs_readme_tolerances PROPERTIES LABELS unit)
