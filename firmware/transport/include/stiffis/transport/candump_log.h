#pragma once
// The can-utils `candump -l` / `canplayer` log line format, for classic frames:
//
//   (1700000000.123456) vcan0 110#0102030405060708
//
// i.e. "(" seconds "." exactly six digits of microseconds ") " interface " " ID "#" data, with
// the ID as 3 hex digits (standard) or 8 (extended), data as 0..8 bytes of two hex digits.
// parse_candump_line() accepts upper or lower case hex and an optional trailing '\r'; it
// refuses (with a status saying why) remote frames ("#R"), CAN FD lines ("##"), extended IDs
// and error frames, none of which the stiffis protocol uses. format_candump_line() writes
// candump's own spelling (upper-case hex, 3-digit ID).
//
// Cost: O(line length), no heap, no OS calls. Re-entrant. Portable (used by the firmware's
// tests and by the host simulator's record/replay).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <stiffis/canproto/frame.h>

namespace stiffis::transport {

/// One log line's content.
struct CandumpRecord {
  std::int64_t time_us = 0;           ///< timestamp in microseconds since the epoch
  std::array<char, 16> interface {};  ///< NUL-terminated interface name (<= 15 chars)
  canproto::Frame frame{};            ///< the classic standard data frame
};

/// Result of parse_candump_line().
enum class CandumpParse : std::uint8_t {
  kOk,
  kEmpty,            ///< blank line (callers usually skip it)
  kBadTimestamp,     ///< not "(digits.6digits)"
  kBadInterface,     ///< missing, or longer than 15 characters
  kBadId,            ///< ID not 3 hex digits, or > 0x7FF
  kExtendedId,       ///< 8-digit (29-bit) ID: not used by the protocol
  kErrorFrame,       ///< error frame (CAN_ERR_FLAG in an 8-digit ID)
  kRemoteFrame,      ///< "#R": remote frame
  kFdFrame,          ///< "##": CAN FD frame
  kBadData,          ///< odd number of hex digits, non-hex, or more than 8 bytes
  kTrailingGarbage,  ///< characters after the data
};

/// Static name of a CandumpParse value.
[[nodiscard]] const char* to_string(CandumpParse status);

/// Parse one line (without or with its '\n'). On kOk fills `out`; otherwise `out` is untouched.
[[nodiscard]] CandumpParse parse_candump_line(std::string_view line, CandumpRecord& out);

/// Longest line format_candump_line() writes, without NUL: "(" 20 "." 6 ") " 15 " " 3 "#" 16.
inline constexpr std::size_t kMaxCandumpLine = 1 + 20 + 1 + 6 + 2 + 15 + 1 + 3 + 1 + 16;

/// Write `record` as one line WITHOUT the trailing newline, NUL-terminated. Returns the number
/// of characters written (excluding NUL), or 0 if `out` is smaller than kMaxCandumpLine + 1 or
/// the record is not representable (id > 0x7FF, dlc > 8, empty interface name).
std::size_t format_candump_line(const CandumpRecord& record, std::span<char> out);

}  // namespace stiffis::transport
