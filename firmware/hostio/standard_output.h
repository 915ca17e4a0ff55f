#pragma once
// Checked standard output for the host programs: output that did not reach its file (a full
// disk, /dev/full, a closed stdout) is an error, not a silent exit 0.
//
//   int main(int argc, char** argv) {
//     hostio::guard_standard_streams();
//     const int code = run(argc, argv);
//     return hostio::finish_standard_output("stiffis eval", code);
//   }
//
// Writes through std::cout and through C stdio's stdout both count: stdout is replaced by a
// stream (fopencookie) that writes to descriptor 1 and keeps the errno of the first failed
// write, and std::cout is routed through it, keeping the order of the two.

#include <optional>
#include <string>

namespace stiffis::hostio {

/// Call first in main(). A closed descriptor 0, 1 or 2 is reopened on /dev/null, read-only
/// for 1 and 2 so that every write fails with EBADF as it would have. Without this the first
/// file the program opens would become "stdout" and receive its output (a temporary file of
/// replace_file(), say). Then installs the recording stdout described above.
void guard_standard_streams();

/// Flushes std::cout and stdout. nullopt when everything written so far reached the file,
/// else the errno text of the (first) failure, e.g. "No space left on device".
[[nodiscard]] std::optional<std::string> standard_output_error();

/// End of main(): with output lost and `exit_code` 0, prints "PROGRAM: stdout: REASON" to
/// stderr and returns 1; otherwise returns `exit_code` (a failure already reported keeps its
/// own message and code).
[[nodiscard]] int finish_standard_output(const char* program, int exit_code);

}  // namespace stiffis::hostio
