#include "source_excerpt.h"

namespace stiffis::cli {

namespace {

// Line `line` (1-based) of `text`, without its '\n' and a CR before it; npos-sized view when the
// text has fewer lines.
bool find_line(std::string_view text, std::uint32_t line, std::string_view& out) {
  std::size_t start = 0;
  for (std::uint32_t l = 1; l < line; ++l) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) return false;
    start = nl + 1;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  out = text.substr(start, end - start);
  if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
  return true;
}

// Bytes of the UTF-8 sequence at `at` (2..4), or 0 when it is not a valid lead and continuation.
std::size_t utf8_length(std::string_view s, std::size_t at) {
  const auto lead = static_cast<unsigned char>(s[at]);
  const std::size_t n = lead >= 0xC2 && lead <= 0xDF   ? 2
                        : lead >= 0xE0 && lead <= 0xEF ? 3
                        : lead >= 0xF0 && lead <= 0xF4 ? 4
                                                       : 0;
  if (n == 0 || at + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[at + k]) & 0xC0) != 0x80) return 0;
  }
  return n;
}

// Cells one byte takes when shown, for choosing the window (walking back from the column).
std::size_t cells_of(unsigned char byte) {
  if (byte == '\t' || (byte >= 0x20 && byte < 0x7f)) return 1;
  if (byte >= 0x80 && byte < 0xC0) return 0;  // a UTF-8 continuation: counted with its lead
  return byte >= 0xC0 ? 1 : 4;
}

}  // namespace

std::string source_excerpt(std::string_view text, fuzzy::SourceLocation where) {
  std::string_view src;
  if (where.line == 0 || !find_line(text, where.line, src)) return {};
  // The readers skip a BOM before they count columns (ruleformat::without_bom), so do we.
  const std::string_view shown =
      where.line == 1 && src.substr(0, 3) == "\xEF\xBB\xBF" ? src.substr(3) : src;
  if (shown.empty()) return {};
  // The caret's byte in `shown`; the end of the line for a column past it.
  const std::size_t column_byte = where.column > 0 ? where.column - 1 : 0;
  const std::size_t caret = column_byte < shown.size() ? column_byte : shown.size();
  std::size_t start = caret;
  for (std::size_t cells = 0; start > 0 && cells < kMaxExcerptChars / 2;) {
    --start;
    cells += cells_of(static_cast<unsigned char>(shown[start]));
  }
  while (start > 0 && start < shown.size() &&
         (static_cast<unsigned char>(shown[start]) & 0xC0) == 0x80) {
    --start;  // not in the middle of a UTF-8 sequence
  }
  std::string line = start > 0 ? "..." : "";
  std::string pad = start > 0 ? "   " : "";
  std::string caret_pad;
  bool caret_placed = false;
  std::size_t cells = 0;
  std::size_t at = start;
  static constexpr char kHex[] = "0123456789abcdef";
  while (at < shown.size() && (cells < kMaxExcerptChars || at <= caret)) {
    const auto byte = static_cast<unsigned char>(shown[at]);
    std::size_t bytes = 1;
    std::string piece;
    if (byte == '\t' || (byte >= 0x20 && byte < 0x7f)) {
      piece.assign(1, static_cast<char>(byte));
    } else if (const std::size_t n = byte >= 0x80 ? utf8_length(shown, at) : 0; n != 0) {
      piece.assign(shown.substr(at, n));
      bytes = n;
    } else {
      piece = {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xf]};
    }
    if (!caret_placed && caret < at + bytes) {
      caret_pad = pad;
      caret_placed = true;
    }
    line.append(piece);
    const std::size_t width = bytes > 1 ? 1 : piece.size();
    // Keep tabs so the caret lines up under the column in a terminal.
    pad.append(width, byte == '\t' ? '\t' : ' ');
    cells += width;
    at += bytes;
  }
  if (at < shown.size()) line.append("...");
  if (!caret_placed) caret_pad = pad;  // the end of the line
  const std::string number = std::to_string(where.line);
  const std::size_t gutter = number.size() < 5 ? 5 - number.size() : 0;
  std::string out(gutter, ' ');
  out.append(number).append(" | ").append(line).append("\n");
  out.append(gutter + number.size(), ' ').append(" | ");
  if (where.column > 0) out.append(caret_pad).append("^");
  out.append("\n");
  return out;
}

}  // namespace stiffis::cli
