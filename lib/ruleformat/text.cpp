#include "ruleformat/text.h"

#include <charconv>
#include <cmath>

namespace stiffis::ruleformat {
namespace {

char ascii_lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

}  // namespace

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  }
  return true;
}

bool parse_scalar(std::string_view text, fuzzy::Scalar& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars refuses '+'
  if (text.empty()) return false;
  // from_chars would also accept "inf", "nan" and hex-free forms only; reject words explicitly.
  const char first = text.front() == '-' && text.size() > 1 ? text[1] : text.front();
  if (!(first == '.' || (first >= '0' && first <= '9'))) return false;
  fuzzy::Scalar parsed{};
  const auto result =
      std::from_chars(text.data(), text.data() + text.size(), parsed, std::chars_format::general);
  if (result.ec != std::errc{} || result.ptr != text.data() + text.size()) return false;
  if (!std::isfinite(parsed)) return false;
  value = parsed;
  return true;
}

std::string_view format_scalar(fuzzy::Scalar value, char (&buffer)[kMaxScalarChars + 1]) {
  if (value == 0) value = 0;  // print -0 as 0
  const auto result = std::to_chars(buffer, buffer + kMaxScalarChars, value);
  const std::size_t length =
      result.ec == std::errc{} ? static_cast<std::size_t>(result.ptr - buffer) : 0;
  buffer[length] = '\0';
  return {buffer, length};
}

const char* hedge_keyword(fuzzy::Hedge h) {
  switch (h) {
    case fuzzy::Hedge::kNone:
      return "";
    case fuzzy::Hedge::kSomewhat:
      return "somewhat ";
    case fuzzy::Hedge::kVery:
      return "very ";
    case fuzzy::Hedge::kExtremely:
      return "extremely ";
    case fuzzy::Hedge::kVeryVery:
      return "very very ";
  }
  return "";
}

}  // namespace stiffis::ruleformat
