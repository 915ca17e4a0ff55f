#pragma once
// Reading a whole input file (rule, robot, config, CSV, trajectory) into memory, for the host
// programs and the firmware's start-up and reload. Every read is bounded and checked:
//   - a directory is refused as "is a directory" (not parsed as an empty file);
//   - a FIFO, device or socket is refused as "is not a regular file" unless the kind allows
//     streams (then it is read to its end, still bounded), so /dev/zero cannot exhaust memory
//     and a FIFO cannot block a reload;
//   - more bytes than the kind's limit is an error, whatever the file claims its size is;
//   - a failed read(2) is an error with its errno text: a partly read file is never parsed.
//
//   std::string text, error;
//   if (!hostio::read_file(path, hostio::kRuleFileLimit, text, error)) fail(path + ": " + error);

#include <cstddef>
#include <string>

namespace stiffis::hostio {

/// What one kind of input file may be.
struct ReadLimit {
  const char* kind;            ///< "rule file", for the message about the size
  std::size_t max_bytes;       ///< longer files are refused
  bool allow_streams = false;  ///< FIFOs and character devices are read (to EOF, bounded)
};

inline constexpr std::size_t kMiB = std::size_t{1} << 20;

/// Rule files (FCL, .fis): a System at full capacity (64 rules, a handful of variables of at
/// most 7 terms, 23-character names) is a few tens of KiB of text; 4 MiB leaves room for any
/// comments and layout, so a bigger file is certainly not a rule file the readers could accept.
inline constexpr ReadLimit kRuleFileLimit{"rule file", 4 * kMiB};
/// Robot files: 6 joints and a tool on lines of at most 256 characters; 1 MiB is thousands of
/// comment lines.
inline constexpr ReadLimit kRobotFileLimit{"robot file", 1 * kMiB};
/// The firmware's config: about 20 keys plus one `input.NAME` per input.
inline constexpr ReadLimit kConfigFileLimit{"config file", 1 * kMiB};
/// Measurement CSV (`stiffis calibrate FILE`): at most 256 records are accepted, so even with
/// wide comment columns 64 MiB is far beyond a valid file. A pipe (`<(...)`) is fine.
inline constexpr ReadLimit kCsvFileLimit{"CSV file", 64 * kMiB, /*allow_streams=*/true};
/// Trajectory CSV of the simulator: 1,000,000 samples of ~100 characters fit in 256 MiB.
inline constexpr ReadLimit kTrajectoryFileLimit{"trajectory file", 256 * kMiB, true};

/// Read all of `path` into `text`. On failure returns false, leaves `text` empty and sets
/// `error` to the reason without the path, e.g. "No such file or directory", "is a directory",
/// "is not a regular file (a character device)", "is larger than 4 MiB, the limit for a rule
/// file", "read failed: Input/output error".
[[nodiscard]] bool read_file(const std::string& path, const ReadLimit& limit, std::string& text,
                             std::string& error);

}  // namespace stiffis::hostio
