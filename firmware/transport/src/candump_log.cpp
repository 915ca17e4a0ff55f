#include <stiffis/transport/candump_log.h>

#include <cstdio>

namespace stiffis::transport {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// Parse `count` hex digits at `at`; false if any is not hex.
bool parse_hex(std::string_view s, std::size_t at, std::size_t count, std::uint32_t& value) {
  if (at + count > s.size()) return false;
  value = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const int h = hex_value(s[at + i]);
    if (h < 0) return false;
    value = (value << 4) | static_cast<std::uint32_t>(h);
  }
  return true;
}

constexpr std::uint32_t kCanErrFlag = 0x20000000u;  // CAN_ERR_FLAG in linux/can.h

}  // namespace

const char* to_string(CandumpParse status) {
  switch (status) {
    case CandumpParse::kOk:
      return "ok";
    case CandumpParse::kEmpty:
      return "empty line";
    case CandumpParse::kBadTimestamp:
      return "timestamp is not (SECONDS.MICROSECONDS)";
    case CandumpParse::kBadInterface:
      return "missing or over-long interface name";
    case CandumpParse::kBadId:
      return "CAN ID is not 3 hex digits <= 7FF";
    case CandumpParse::kExtendedId:
      return "extended (29-bit) ID not supported";
    case CandumpParse::kErrorFrame:
      return "error frame not supported";
    case CandumpParse::kRemoteFrame:
      return "remote frame not supported";
    case CandumpParse::kFdFrame:
      return "CAN FD frame not supported";
    case CandumpParse::kBadData:
      return "data is not 0..8 bytes of hex pairs";
    case CandumpParse::kTrailingGarbage:
      return "unexpected characters after the data";
  }
  return "?";
}

CandumpParse parse_candump_line(std::string_view line, CandumpRecord& out) {
  while (!line.empty() && is_space(line.back())) line.remove_suffix(1);
  while (!line.empty() && is_space(line.front())) line.remove_prefix(1);
  if (line.empty()) return CandumpParse::kEmpty;

  // "(SECONDS.UUUUUU)"
  if (line[0] != '(') return CandumpParse::kBadTimestamp;
  std::size_t i = 1;
  std::int64_t seconds = 0;
  std::size_t digits = 0;
  while (i < line.size() && line[i] >= '0' && line[i] <= '9') {
    if (++digits > 18) return CandumpParse::kBadTimestamp;  // would overflow int64 microseconds
    seconds = seconds * 10 + (line[i] - '0');
    ++i;
  }
  if (digits == 0 || i >= line.size() || line[i] != '.') return CandumpParse::kBadTimestamp;
  ++i;
  std::int64_t micros = 0;
  for (int k = 0; k < 6; ++k, ++i) {
    if (i >= line.size() || line[i] < '0' || line[i] > '9') return CandumpParse::kBadTimestamp;
    micros = micros * 10 + (line[i] - '0');
  }
  if (i >= line.size() || line[i] != ')') return CandumpParse::kBadTimestamp;
  if (seconds > (INT64_MAX - 999'999) / 1'000'000) return CandumpParse::kBadTimestamp;
  ++i;

  // " IFACE "
  if (i >= line.size() || line[i] != ' ') return CandumpParse::kBadInterface;
  ++i;
  const std::size_t name_start = i;
  while (i < line.size() && !is_space(line[i])) ++i;
  const std::size_t name_length = i - name_start;
  if (name_length == 0 || name_length > 15) return CandumpParse::kBadInterface;
  if (i >= line.size() || line[i] != ' ') return CandumpParse::kBadInterface;
  ++i;

  // "ID#"
  const std::size_t id_start = i;
  while (i < line.size() && line[i] != '#' && !is_space(line[i])) ++i;
  if (i >= line.size() || line[i] != '#') return CandumpParse::kBadId;
  const std::size_t id_length = i - id_start;
  std::uint32_t id = 0;
  if (!parse_hex(line, id_start, id_length, id)) return CandumpParse::kBadId;
  if (id_length == 8)
    return (id & kCanErrFlag) != 0 ? CandumpParse::kErrorFrame : CandumpParse::kExtendedId;
  if (id_length != 3 || id > 0x7FF) return CandumpParse::kBadId;
  ++i;

  if (i < line.size() && line[i] == '#') return CandumpParse::kFdFrame;
  if (i < line.size() && (line[i] == 'R' || line[i] == 'r')) return CandumpParse::kRemoteFrame;

  canproto::Frame frame;
  frame.id = static_cast<std::uint16_t>(id);
  std::uint8_t count = 0;
  while (i < line.size() && !is_space(line[i])) {
    std::uint32_t byte = 0;
    if (count == 8 || !parse_hex(line, i, 2, byte)) return CandumpParse::kBadData;
    frame.data[count++] = static_cast<std::uint8_t>(byte);
    i += 2;
  }
  frame.dlc = count;
  if (i != line.size()) return CandumpParse::kTrailingGarbage;

  out.time_us = seconds * 1'000'000 + micros;
  out.interface = {};
  for (std::size_t k = 0; k < name_length; ++k) out.interface[k] = line[name_start + k];
  out.frame = frame;
  return CandumpParse::kOk;
}

std::size_t format_candump_line(const CandumpRecord& record, std::span<char> out) {
  if (out.size() < kMaxCandumpLine + 1) return 0;
  if (record.frame.id > 0x7FF || record.frame.dlc > 8 || record.interface[0] == '\0') return 0;
  if (record.time_us < 0) return 0;
  std::size_t name_length = 0;
  while (name_length < record.interface.size() && record.interface[name_length] != '\0') {
    ++name_length;
  }
  if (name_length > 15) return 0;
  const long long seconds = record.time_us / 1'000'000;
  const long long micros = record.time_us % 1'000'000;
  int n = std::snprintf(out.data(), out.size(), "(%lld.%06lld) %.*s %03X#", seconds, micros,
                        static_cast<int>(name_length), record.interface.data(),
                        static_cast<unsigned>(record.frame.id));
  if (n < 0) return 0;
  auto at = static_cast<std::size_t>(n);
  static constexpr char kHex[] = "0123456789ABCDEF";
  for (std::size_t k = 0; k < record.frame.dlc; ++k) {
    out[at++] = kHex[record.frame.data[k] >> 4];
    out[at++] = kHex[record.frame.data[k] & 0x0F];
  }
  out[at] = '\0';
  return at;
}

}  // namespace stiffis::transport
