#include "console.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "semihosting.h"

namespace stiffis::mcu_test {

void print_line(const char* text) {
  mcu::semihost_write(text);
  mcu::semihost_write("\n");
}

void print_format(const char* format, ...) {
  char line[200];
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(line, sizeof line, format, arguments);
  va_end(arguments);
  print_line(line);
}

const char* format_number(double value, char* out) {
  char* p = out;
  if (std::isnan(value)) {
    std::snprintf(out, 16, "nan");
    return out;
  }
  if (value < 0) {
    *p++ = '-';
    value = -value;
  }
  if (std::isinf(value) || value == 0) {
    std::snprintf(p, 8, value == 0 ? "0" : "inf");
    return out;
  }
  int exponent = 0;
  while (value >= 10) {
    value /= 10;
    ++exponent;
  }
  while (value < 1) {
    value *= 10;
    --exponent;
  }
  // Six significant digits, rounded; a carry (9.999995 -> 10.0000) moves the exponent.
  long digits = std::lround(value * 1e5);
  if (digits >= 1'000'000) {
    digits /= 10;
    ++exponent;
  }
  std::snprintf(p, 22, "%ld.%05lde%+03d", digits / 100'000, digits % 100'000, exponent);
  return out;
}

}  // namespace stiffis::mcu_test
