#pragma once
// candump -l log files for the simulator: read a whole log for --replay, append frames for
// --record. The line format itself is firmware/transport/candump_log.h.

#include <cstdio>
#include <string>
#include <vector>

#include "transport/candump_log.h"

namespace stiffis::hostsim {

/// Reads every frame of a candump -l log. Blank lines are skipped; any other unparsable line is
/// an error "FILE:LINE: reason" (remote, FD, extended and error frames are not protocol frames).
bool read_candump_log(const std::string& path, std::vector<transport::CandumpRecord>& out,
                      std::string& error);

/// Appends frames to a candump -l log (buffered; flushed by close() and the destructor).
class CandumpWriter {
 public:
  CandumpWriter() = default;
  ~CandumpWriter() { close(); }
  CandumpWriter(const CandumpWriter&) = delete;
  CandumpWriter& operator=(const CandumpWriter&) = delete;
  /// Create/truncate `path`. False with `error` when it cannot be written.
  bool open(const std::string& path, std::string& error);
  /// One line; `time_us` since the epoch (kernel timestamp of the frame).
  void write(std::int64_t time_us, const char* interface, const canproto::Frame& frame);
  /// Lines written so far.
  [[nodiscard]] std::size_t lines() const { return lines_; }
  /// Flush and close (idempotent).
  void close();
  /// True between a successful open() and close().
  [[nodiscard]] bool is_open() const { return file_ != nullptr; }

 private:
  std::FILE* file_ = nullptr;
  std::size_t lines_ = 0;
};

}  // namespace stiffis::hostsim
