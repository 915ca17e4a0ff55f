#include <stiffis/ruleformat/text.h>

#include <charconv>
#include <cmath>
#include <version>

#include "decimal_fallback.h"
#include "echo.h"
#include "fcl_spelling.h"

namespace stiffis::ruleformat {
namespace {

char ascii_lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

// Decimal exponent of the first significant digit of a well-formed decimal, saturated: only its
// sign matters, to tell a too-small magnitude from a too-large one.
[[maybe_unused]] long long leading_exponent(std::string_view text) {  // from_chars only
  std::size_t i = 0;
  long long digits_before_point = 0;
  long long first_significant = -1;  // index among all mantissa digits
  long long digit_index = 0;
  bool after_point = false;
  for (; i < text.size() && text[i] != 'e' && text[i] != 'E'; ++i) {
    if (text[i] == '.') {
      after_point = true;
      continue;
    }
    if (text[i] < '0' || text[i] > '9') continue;  // the sign
    if (!after_point) ++digits_before_point;
    if (first_significant < 0 && text[i] != '0') first_significant = digit_index;
    ++digit_index;
  }
  long long exponent = 0;
  bool negative = false;
  if (i < text.size()) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) negative = text[i++] == '-';
    for (; i < text.size(); ++i) {
      if (exponent < 1'000'000'000) exponent = exponent * 10 + (text[i] - '0');
    }
  }
  return (negative ? -exponent : exponent) + digits_before_point - first_significant - 1;
}

}  // namespace

bool text_size_fits(std::string_view text, fuzzy::Diagnostic& error) {
  if (text.size() <= kMaxRuleTextBytes) return true;
  error.set({}, "rule text of %zu bytes is too large: the readers take at most %zu", text.size(),
            kMaxRuleTextBytes);
  return false;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  }
  return true;
}

NumberStatus parse_number(std::string_view text, fuzzy::Scalar& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars refuses '+'
  if (text.empty()) return NumberStatus::kMalformed;
  // from_chars would also accept "inf", "nan" and hex-free forms only; reject words explicitly.
  const char first = text.front() == '-' && text.size() > 1 ? text[1] : text.front();
  if (!(first == '.' || (first >= '0' && first <= '9'))) return NumberStatus::kMalformed;
  fuzzy::Scalar parsed{};
#if defined(__cpp_lib_to_chars)
  const auto result =
      std::from_chars(text.data(), text.data() + text.size(), parsed, std::chars_format::general);
  if (result.ptr != text.data() + text.size()) return NumberStatus::kMalformed;
  if (result.ec == std::errc::result_out_of_range) {
    return leading_exponent(text) < 0 ? NumberStatus::kUnderflow : NumberStatus::kOverflow;
  }
  if (result.ec != std::errc{}) return NumberStatus::kMalformed;
#else
  // A C++ library without floating-point from_chars (emscripten's libc++ 14).
  static_assert(sizeof(fuzzy::Scalar) == sizeof(double), "the fallback parses double only");
  switch (detail::decimal_to_double(text, parsed)) {
    case detail::DecimalParse::kOk:
      break;
    case detail::DecimalParse::kMalformed:
      return NumberStatus::kMalformed;
    case detail::DecimalParse::kUnderflow:
      return NumberStatus::kUnderflow;
    case detail::DecimalParse::kOverflow:
      return NumberStatus::kOverflow;
  }
#endif
  if (!std::isfinite(parsed)) return NumberStatus::kOverflow;
  value = parsed;
  return NumberStatus::kOk;
}

bool parse_scalar(std::string_view text, fuzzy::Scalar& value) {
  return parse_number(text, value) == NumberStatus::kOk;
}

void set_number_error(fuzzy::Diagnostic& error, fuzzy::SourceLocation at, std::string_view text,
                      NumberStatus status) {
  const Echo quoted = echo(text);
  switch (status) {
    case NumberStatus::kUnderflow:
      error.set(at,
                "number '%s' is out of range (underflow): its magnitude is below the smallest "
                "double, 4.9e-324",
                quoted.c_str());
      return;
    case NumberStatus::kOverflow:
      error.set(at,
                "number '%s' is out of range (overflow): its magnitude is above the largest "
                "double, 1.8e308",
                quoted.c_str());
      return;
    case NumberStatus::kOk:
    case NumberStatus::kMalformed:
      break;
  }
  error.set(at, "malformed number '%s'", quoted.c_str());
}

std::string_view hedge_keyword(fuzzy::Hedge h) {
  return detail::written_spelling(detail::kFclHedges, h);
}

}  // namespace stiffis::ruleformat
