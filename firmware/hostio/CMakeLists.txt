# Host-side I/O shared by the firmware and the host tools (`stiffis`, `stiffis-hostsim`):
# bounded, checked reads of whole files, atomic replacement of an output file, checked
# standard output, and the one command-line parser of the three programs. POSIX calls and
# std::string, so it is not part of the portable lib/.
add_library(stiffis_hostio STATIC read_file.cpp replace_file.cpp standard_output.cpp
            command_line.cpp)
target_include_directories(stiffis_hostio PUBLIC ${PROJECT_SOURCE_DIR}/firmware)
target_link_libraries(stiffis_hostio PRIVATE stiffis_warnings)
