#include "hostio/read_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace stiffis::hostio {
namespace {

const char* type_name(mode_t mode) {
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a file";
}

std::string size_text(std::size_t bytes) {
  if (bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every return path.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  [[nodiscard]] int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

bool read_file(const std::string& path, const ReadLimit& limit, std::string& text,
               std::string& error) {
  text.clear();
  // O_NONBLOCK: opening a FIFO without a writer must not hang before fstat() can refuse it.
  const int flags = O_RDONLY | O_CLOEXEC | O_NOCTTY | (limit.allow_streams ? 0 : O_NONBLOCK);
  const Descriptor fd(::open(path.c_str(), flags));
  if (fd.get() < 0) {
    error = errno == EISDIR ? "is a directory" : std::strerror(errno);
    return false;
  }
  struct stat st {};
  if (::fstat(fd.get(), &st) != 0) {
    error = std::string("cannot stat: ") + std::strerror(errno);
    return false;
  }
  if (S_ISDIR(st.st_mode)) {
    error = "is a directory";
    return false;
  }
  const bool regular = S_ISREG(st.st_mode);
  if (!regular && !(limit.allow_streams && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)))) {
    error = std::string("is not a regular file (") + type_name(st.st_mode) + ")";
    return false;
  }
  const std::string too_big =
      "is larger than " + size_text(limit.max_bytes) + ", the limit for a " + limit.kind;
  if (regular && static_cast<std::size_t>(st.st_size) > limit.max_bytes) {
    error = too_big;
    return false;
  }
  if (regular) text.reserve(static_cast<std::size_t>(st.st_size));
  // The size from fstat() is only a hint (the file may grow, /proc reports 0): read to EOF,
  // but never more than one byte past the limit.
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = std::string("read failed: ") + std::strerror(errno);
      text.clear();
      return false;
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > limit.max_bytes) {
      error = too_big;
      text.clear();
      return false;
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace stiffis::hostio
