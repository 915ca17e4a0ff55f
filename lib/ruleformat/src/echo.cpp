#include "echo.h"

namespace stiffis::ruleformat {

Echo echo(std::string_view source) {
  static constexpr char kHex[] = "0123456789abcdef";
  Echo out;
  std::size_t n = 0;
  const std::size_t shown = source.size() < kMaxEchoChars ? source.size() : kMaxEchoChars;
  for (std::size_t i = 0; i < shown; ++i) {
    const auto byte = static_cast<unsigned char>(source[i]);
    if (byte >= 0x20 && byte < 0x7f) {
      out.text[n++] = static_cast<char>(byte);
    } else {
      out.text[n++] = '\\';
      out.text[n++] = 'x';
      out.text[n++] = kHex[byte >> 4];
      out.text[n++] = kHex[byte & 0xf];
    }
  }
  if (shown < source.size()) {
    for (int k = 0; k < 3; ++k) out.text[n++] = '.';
  }
  out.text[n] = '\0';
  return out;
}

}  // namespace stiffis::ruleformat
