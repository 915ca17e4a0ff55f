#pragma once
// Internal to ruleformat: decimal text -> double without <charconv>'s floating-point overloads,
// for C++ libraries that lack them (emscripten 3.1.6's libc++ 14, the studio's WebAssembly
// build). text.cpp uses it only where __cpp_lib_to_chars is not defined; it is built everywhere
// so that tests/ruleformat checks it against std::from_chars. The way back, double -> text, is
// stiffis::text's (lib/text/src/shortest_fallback.h): the core formats no floating-point number.
// Contract: no heap, no exceptions, no state (re-entrant); the C library's strtod in the "C"
// locale (the core never sets another), correctly rounded in glibc and musl.

#include <cstddef>
#include <string_view>

namespace stiffis::ruleformat::detail {

/// What decimal_to_double() found.
enum class DecimalParse : unsigned char {
  kOk,         ///< `value` holds the correctly rounded double
  kMalformed,  ///< not [-]digits[.digits][(e|E)[+-]digits] with a digit in the mantissa, or
               ///< longer than kMaxDecimalChars
  kUnderflow,  ///< a non-zero mantissa that rounds to 0
  kOverflow,   ///< rounds to infinity
};

/// Longest number text decimal_to_double() takes (strtod needs a NUL-terminated copy); 767
/// significant digits decide every double, so no real rule file comes near it.
inline constexpr std::size_t kMaxDecimalChars = 1023;

/// All of `text` as a double, as std::from_chars(general) reads it: subnormals are values,
/// results that round to 0 or infinity are out of range. `value` is written only on kOk.
[[nodiscard]] DecimalParse decimal_to_double(std::string_view text, double& value);

}  // namespace stiffis::ruleformat::detail
