#pragma once
// Where the node's supervision writes its few lines (input stale / fresh, missed periods),
// passed in: the firmware's lock-free log ring, a UART on a microcontroller, a list in tests.
//
// Contract for implementations: write() must not block and must not allocate in the cycle (drop
// and count a line rather than wait); `line` is a NUL-terminated text without a trailing newline
// or program prefix, valid only during the call. One thread per log at a time.

namespace stiffis::node {

class Log {
 public:
  virtual ~Log() = default;
  /// Record one line (copy it: it is the caller's buffer).
  virtual void write(const char* line) = 0;
};

}  // namespace stiffis::node
