#include "shortest_fallback.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace stiffis::ruleformat::detail {

std::size_t double_to_shortest(double value, char* buffer, std::size_t capacity) {
  // The shortest precision whose correctly rounded %e text reads back to the value.
  char scientific[40];
  int precision = 0;
  for (; precision < 17; ++precision) {
    std::snprintf(scientific, sizeof scientific, "%.*e", precision, value);
    if (std::strtod(scientific, nullptr) == value) break;
  }
  std::snprintf(scientific, sizeof scientific, "%.*e", precision, value);
  // Split "-d.ddde+XX" into sign, digits and decimal exponent.
  const char* p = scientific;
  const bool negative = *p == '-';
  if (negative) ++p;
  char digits[20]{};
  std::size_t n = 0;
  for (; *p != 'e'; ++p) {
    if (*p != '.') digits[n++] = *p;
  }
  const int exponent = std::atoi(p + 1);
  // %e style as to_chars writes it: at least two exponent digits.
  char e_style[40];
  std::size_t e_length = 0;
  if (negative) e_style[e_length++] = '-';
  e_style[e_length++] = digits[0];
  if (n > 1) {
    e_style[e_length++] = '.';
    for (std::size_t k = 1; k < n; ++k) e_style[e_length++] = digits[k];
  }
  e_length += static_cast<std::size_t>(std::snprintf(e_style + e_length, sizeof e_style - e_length,
                                                     "e%c%02d", exponent < 0 ? '-' : '+',
                                                     exponent < 0 ? -exponent : exponent));
  // %f style: the digits with the point moved; up to 330 characters (5e-324, or 1.8e308).
  char f_style[400];
  std::size_t f_length = 0;
  if (negative) f_style[f_length++] = '-';
  const auto count = static_cast<int>(n);
  if (exponent < 0) {
    f_style[f_length++] = '0';
    f_style[f_length++] = '.';
    for (int k = 0; k < -exponent - 1; ++k) f_style[f_length++] = '0';
    for (std::size_t k = 0; k < n; ++k) f_style[f_length++] = digits[k];
  } else if (exponent >= count - 1) {
    // An integer: to_chars prints the double's exact value (the digits after the shortest ones
    // are not zeros above 2^53); below that the integer is the double itself.
    f_length = static_cast<std::size_t>(std::snprintf(f_style, sizeof f_style, "%.0f", value));
  } else {
    for (int k = 0; k < count; ++k) {
      if (k == exponent + 1) f_style[f_length++] = '.';
      f_style[f_length++] = digits[k];
    }
  }
  const bool fixed = f_length <= e_length;
  const char* chosen = fixed ? f_style : e_style;
  const std::size_t length = fixed ? f_length : e_length;
  if (length > capacity) return 0;
  std::memcpy(buffer, chosen, length);
  return length;
}

}  // namespace stiffis::ruleformat::detail
