#include "decimal_fallback.h"

#include <cmath>
#include <cstdlib>
#include <cstring>

namespace stiffis::ruleformat::detail {

namespace {

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// [-]digits[.digits][(e|E)[+-]digits], at least one mantissa digit; sets `nonzero` when a
// mantissa digit is not 0.
bool well_formed(std::string_view t, bool& nonzero) {
  std::size_t i = 0;
  if (i < t.size() && t[i] == '-') ++i;
  std::size_t digits = 0;
  nonzero = false;
  for (; i < t.size() && is_digit(t[i]); ++i, ++digits) nonzero = nonzero || t[i] != '0';
  if (i < t.size() && t[i] == '.') {
    for (++i; i < t.size() && is_digit(t[i]); ++i, ++digits) nonzero = nonzero || t[i] != '0';
  }
  if (digits == 0) return false;
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    ++i;
    if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    for (; i < t.size() && is_digit(t[i]); ++i) ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == t.size();
}

}  // namespace

DecimalParse decimal_to_double(std::string_view text, double& value) {
  bool nonzero = false;
  if (text.size() > kMaxDecimalChars || !well_formed(text, nonzero)) {
    return DecimalParse::kMalformed;
  }
  char copy[kMaxDecimalChars + 1];
  std::memcpy(copy, text.data(), text.size());
  copy[text.size()] = '\0';
  const double parsed = std::strtod(copy, nullptr);
  if (std::isinf(parsed)) return DecimalParse::kOverflow;
  if (parsed == 0 && nonzero) return DecimalParse::kUnderflow;
  value = parsed;
  return DecimalParse::kOk;
}

}  // namespace stiffis::ruleformat::detail
