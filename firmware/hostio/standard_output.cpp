#include "hostio/standard_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <streambuf>

namespace stiffis::hostio {
namespace {

// errno of the first write to descriptor 1 that failed; 0 while none did. glibc drops the
// buffer of a stream whose write failed, so a later fflush() succeeds and the errno is gone:
// the program's stdout is therefore replaced by a stream that writes through this recorder.
int first_stdout_errno = 0;

ssize_t write_to_descriptor_1(void* /*cookie*/, const char* data, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(STDOUT_FILENO, data + done, size - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (first_stdout_errno == 0) first_stdout_errno = errno;
      return -1;
    }
    done += static_cast<std::size_t>(n);
  }
  return static_cast<ssize_t>(size);
}

// std::cout's default buffer is bound to the stdout of program start; this one writes through
// whatever `stdout` is now, unbuffered itself, so the order with printf is kept.
class StdoutForwarder : public std::streambuf {
 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    return std::fputc(traits_type::to_char_type(c), stdout) == EOF ? traits_type::eof() : c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    return static_cast<std::streamsize>(std::fwrite(s, 1, static_cast<std::size_t>(n), stdout));
  }
  int sync() override { return std::fflush(stdout) == 0 ? 0 : -1; }
};

void reopen_if_closed(int fd, int flags) {
  if (::fcntl(fd, F_GETFD) != -1 || errno != EBADF) return;
  const int opened = ::open("/dev/null", flags);
  if (opened >= 0 && opened != fd) {
    ::dup2(opened, fd);
    ::close(opened);
  }
}

}  // namespace

void guard_standard_streams() {
  // In order: open() returns the lowest free descriptor, so each lands on its own number.
  reopen_if_closed(0, O_RDONLY);
  reopen_if_closed(1, O_RDONLY);
  reopen_if_closed(2, O_RDONLY);
  cookie_io_functions_t functions{};
  functions.write = write_to_descriptor_1;
  std::fflush(stdout);
  if (std::FILE* recorded = fopencookie(nullptr, "w", functions)) {
    // The buffering stdio would have chosen: by line on a terminal, fully otherwise.
    std::setvbuf(recorded, nullptr, ::isatty(STDOUT_FILENO) ? _IOLBF : _IOFBF, BUFSIZ);
    stdout = recorded;
  }
  // Never destroyed: std::ios_base::Init flushes std::cout after the statics of this file
  // are gone, so a static object here would be a dangling buffer at exit.
  static StdoutForwarder* const forwarder = new StdoutForwarder;
  std::cout.rdbuf(forwarder);
}

std::optional<std::string> standard_output_error() {
  std::cout.flush();
  const bool flushed = std::fflush(stdout) == 0;
  if (first_stdout_errno != 0) return std::string(std::strerror(first_stdout_errno));
  if (!flushed || std::ferror(stdout) != 0 || !std::cout) return std::string("a write failed");
  return std::nullopt;
}

int finish_standard_output(const char* program, int exit_code) {
  const std::optional<std::string> error = standard_output_error();
  if (!error || exit_code != 0) return exit_code;
  std::fprintf(stderr, "%s: stdout: %s\n", program, error->c_str());
  return 1;
}

}  // namespace stiffis::hostio
