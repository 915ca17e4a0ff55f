#include <stiffis/text/number.h>

#include <charconv>
#include <cstdio>
#include <version>

#include "shortest_fallback.h"

namespace stiffis::ruleformat {

std::string_view format_scalar(fuzzy::Scalar value, char (&buffer)[kMaxScalarChars + 1]) {
  if (value == 0) value = 0;  // print -0 as 0
#if defined(__cpp_lib_to_chars)
  const auto result = std::to_chars(buffer, buffer + kMaxScalarChars, value);
  const std::size_t length =
      result.ec == std::errc{} ? static_cast<std::size_t>(result.ptr - buffer) : 0;
#else
  const std::size_t length = detail::double_to_shortest(value, buffer, kMaxScalarChars);
#endif
  buffer[length] = '\0';
  return {buffer, length};
}

}  // namespace stiffis::ruleformat

namespace stiffis::text {

std::string_view format_number(const fuzzy::MessageNumber& number, std::span<char> buffer) {
  if (buffer.empty()) return {};
  int written = 0;
  switch (number.style) {
    case fuzzy::NumberStyle::kExact:
      written = std::snprintf(buffer.data(), buffer.size(), "%.17g", number.value);
      break;
    case fuzzy::NumberStyle::kGeneral:
      written = std::snprintf(buffer.data(), buffer.size(), "%g", number.value);
      break;
    case fuzzy::NumberStyle::kWhole:
      written = std::snprintf(buffer.data(), buffer.size(), "%.0f", number.value);
      break;
    case fuzzy::NumberStyle::kShortest: {
      // The value was a Scalar, which a double holds exactly: its shortest text is the Scalar's.
      char shortest[ruleformat::kMaxScalarChars + 1];
      const std::string_view text =
          ruleformat::format_scalar(static_cast<fuzzy::Scalar>(number.value), shortest);
      written = std::snprintf(buffer.data(), buffer.size(), "%.*s", static_cast<int>(text.size()),
                              text.data());
      break;
    }
  }
  if (written < 0) {
    buffer[0] = '\0';
    return {buffer.data(), 0};
  }
  const auto length = static_cast<std::size_t>(written);
  return {buffer.data(), length < buffer.size() ? length : buffer.size() - 1};
}

}  // namespace stiffis::text
