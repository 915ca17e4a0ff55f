#pragma once
// The image's console output over semihosting, without floating-point printf (newlib-nano's
// printf has none unless _printf_float is linked, and the image must not need it): lines of
// text, integers and numbers in scientific notation formatted here.
//
// Cost: O(length) per call plus one semihosting trap per line. Memory: a line buffer on the
// stack. Re-entrancy: one context at a time.

#include <cstdint>

namespace stiffis::mcu_test {

/// One line: `text` and a newline.
void print_line(const char* text);

/// A line built from printf-style `format` (integers and strings only: no %f/%g).
[[gnu::format(printf, 1, 2)]] void print_format(const char* format, ...);

/// `value` as "-1.23457e-05" (6 significant digits), "0", "nan" or "inf" into `out` (at least
/// 24 characters); returns `out`. Accurate to the printed digits (it scales by powers of ten in
/// double).
const char* format_number(double value, char* out);

}  // namespace stiffis::mcu_test
