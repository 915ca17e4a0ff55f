// Deliberately formats floating-point numbers: check_core_float_text.py must refuse exactly the
// two marked lines, and not the comment, the "%%g", the integer conversions or the parsing.
// Scanned only, never compiled. In a comment, "%.17g" is not code.
#include <charconv>
#include <cstdio>

int float_text_sample(char* buffer, unsigned size, double value, int count) {
  double parsed = 0;
  std::from_chars(buffer, buffer + size, parsed);  // parsing: fine
  std::snprintf(buffer, size, "%d items, 100%%g, %zu, %s", count, sizeof parsed, "x");  // fine
  std::snprintf(buffer, size, "weight %g is outside [0, 1]", value);                  // refused: %g
  return static_cast<int>(std::to_chars(buffer, buffer + size, value).ptr - buffer);  // refused
}
