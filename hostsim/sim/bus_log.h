#pragma once
// candump -l log files for the simulator: read a whole log for --replay, write frames for
// --record. The line format itself is firmware/transport/candump_log.h.

#include <cstdio>
#include <string>
#include <vector>

#include <stiffis/transport/candump_log.h>
#include "hostio/replace_file.h"

namespace stiffis::hostsim {

/// Reads every frame of a candump -l log. Blank lines are skipped; any other unparsable line is
/// an error "FILE:LINE: reason" (remote, FD, extended and error frames are not protocol frames).
bool read_candump_log(const std::string& path, std::vector<transport::CandumpRecord>& out,
                      std::string& error);

/// Writes frames as a candump -l log. The log appears at `path` whole, only when close()
/// succeeds (hostio::ReplacementFile); until then it grows in a hidden temporary file beside
/// it, which the destructor removes if close() was never called.
class CandumpWriter {
 public:
  /// Checks `path` (refusing symbolic links, read-only files, ...) and creates the temporary
  /// file. False with `error` ("PATH: cannot write: reason") when it cannot be written.
  [[nodiscard]] bool open(const std::string& path, std::string& error);
  /// One line; `time_us` since the epoch (kernel timestamp of the frame).
  void write(std::int64_t time_us, const char* interface, const canproto::Frame& frame);
  /// Lines written so far.
  [[nodiscard]] std::size_t lines() const { return lines_; }
  /// Puts the log in place. False with `error` when a write or the rename failed.
  [[nodiscard]] bool close(std::string& error);
  /// True between a successful open() and close().
  [[nodiscard]] bool is_open() const { return file_.stream() != nullptr; }

 private:
  std::string path_;
  hostio::ReplacementFile file_;
  std::size_t lines_ = 0;
};

}  // namespace stiffis::hostsim
