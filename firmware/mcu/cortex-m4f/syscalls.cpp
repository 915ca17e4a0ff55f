// The newlib system calls a bare-metal image can reach, reduced to what a board without an OS
// has: no heap (_sbrk refuses), no files (fd 1 and 2 go to the semihosting console, everything
// else fails with EBADF), exit through semihosting. Only the ones an image references are
// linked (--gc-sections).
#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>

#include "semihosting.h"

#undef errno
extern "C" int errno;

extern "C" {

void* _sbrk(std::ptrdiff_t) {
  errno = ENOMEM;
  return reinterpret_cast<void*>(-1);
}

int _write(int fd, const char* data, int length) {
  if (fd != 1 && fd != 2) {
    errno = EBADF;
    return -1;
  }
  // SYS_WRITE0 takes a NUL-terminated string: send the bytes in small terminated pieces.
  char piece[65];
  int sent = 0;
  while (sent < length) {
    int n = 0;
    while (n < 64 && sent + n < length) {
      piece[n] = data[sent + n];
      ++n;
    }
    piece[n] = '\0';
    stiffis::mcu::semihost_write(piece);
    sent += n;
  }
  return length;
}

int _read(int, char*, int) {
  errno = EBADF;
  return -1;
}
int _close(int) {
  errno = EBADF;
  return -1;
}
int _lseek(int, int, int) {
  errno = EBADF;
  return -1;
}
int _fstat(int, struct stat* st) {
  st->st_mode = S_IFCHR;
  return 0;
}
int _isatty(int fd) {
  return fd <= 2 ? 1 : 0;
}
int _getpid() {
  return 1;
}
int _kill(int, int) {
  errno = EINVAL;
  return -1;
}
[[noreturn]] void _exit(int status) {
  stiffis::mcu::semihost_exit(status);
}

}  // extern "C"
