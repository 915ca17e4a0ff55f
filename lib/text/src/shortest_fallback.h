#pragma once
// Internal to stiffis::text: double -> shortest decimal text without <charconv>'s floating-point
// overloads, for C++ libraries that lack them (emscripten 3.1.6's libc++ 14, the studio's
// WebAssembly build). number.cpp uses it only where __cpp_lib_to_chars is not defined; it is
// built everywhere so that tests/ruleformat checks it against std::to_chars.
// Contract: no heap, no exceptions, no state (re-entrant); the C library's snprintf and strtod
// in the "C" locale (the core never sets another), both correctly rounded in glibc and musl.

#include <cstddef>

namespace stiffis::ruleformat::detail {

/// std::to_chars(first, last, value) for a finite value: the shortest digits that read back to
/// `value`, in %f or %e style, whichever is shorter (%f on a tie). Returns the characters
/// written (no NUL), or 0 when they do not fit in `capacity`.
[[nodiscard]] std::size_t double_to_shortest(double value, char* buffer, std::size_t capacity);

}  // namespace stiffis::ruleformat::detail
