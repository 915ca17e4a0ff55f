#pragma once
// Whole-file text helpers and the outcome of a program run, for the tests that run the built
// binaries or look at the files they write.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace stiffis::test {

/// The bytes of `p` ("" when it cannot be read).
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Replace `p` with `text`.
inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

/// What a program run left: its exit code (128 + signal when killed) and its output.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `command` with the shell; it must send its stdout and stderr to the files `stdout` and
/// `stderr` of `dir`, which the Outcome then holds.
inline Outcome run_shell(const std::string& command, const std::filesystem::path& dir) {
  const int status = std::system(command.c_str());
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(dir / "stdout");
  r.err = read_text(dir / "stderr");
  return r;
}

}  // namespace stiffis::test
