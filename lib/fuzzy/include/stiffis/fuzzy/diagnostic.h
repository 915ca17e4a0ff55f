#pragma once
// A load-time error, compiler style: `FILE:LINE:COL: error: message`. Fixed size, no heap: a
// plain value the caller owns; set() writes only that object (O(message length)), so distinct
// Diagnostics may be filled from different threads.
//
// Numbers are kept as values, not text: the core never formats a floating-point number (a
// microcontroller's printf may lack it, and newlib-nano's costs 10-20 KiB). A message with
// numbers holds one '#' (kNumberMark) where each number goes, and the number itself in
// `numbers`. The core alone shows that text, e.g. "rule 3: weight # is outside [0, 1]";
// stiffis::text (stiffis/text/diagnostic.h) writes the numbers in, exactly as printf's `%.17g`
// (or the style set() was given) would have, so a host prints the message it always printed.

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string_view>

namespace stiffis::fuzzy {

/// Where a construct stands in its rule file (1-based; 0 means "not from a file").
struct SourceLocation {
  std::uint32_t line = 0;    ///< 1-based line
  std::uint32_t column = 0;  ///< 1-based column, in bytes
};

/// How stiffis::text writes a number of a message: the conversion the message stands for.
enum class NumberStyle : std::uint8_t {
  kExact,     ///< printf "%.17g": the digits that read back to the same double
  kGeneral,   ///< printf "%g": six significant digits, for stated bounds (1e+12)
  kWhole,     ///< printf "%.0f": a count that was read as a number ("MF4")
  kShortest,  ///< the shortest text that reads back (std::to_chars), -0 written as 0
};

/// One number of a message: its value, its style and where its '#' stands in the text.
struct MessageNumber {
  double value = 0;                         ///< the number (a float Scalar widens exactly)
  NumberStyle style = NumberStyle::kExact;  ///< how the text target writes it
  std::uint8_t offset = 0;                  ///< index of its '#' in Diagnostic::text (set() fills)
};

/// `value` written as printf's "%.17g" would.
[[nodiscard]] constexpr MessageNumber exact_number(double value) {
  return {value, NumberStyle::kExact, 0};
}
/// `value` written as printf's "%g" would.
[[nodiscard]] constexpr MessageNumber general_number(double value) {
  return {value, NumberStyle::kGeneral, 0};
}
/// `value` written as printf's "%.0f" would.
[[nodiscard]] constexpr MessageNumber whole_number(double value) {
  return {value, NumberStyle::kWhole, 0};
}
/// `value` as the shortest text that reads back to it (the writers' form).
[[nodiscard]] constexpr MessageNumber shortest_number(double value) {
  return {value, NumberStyle::kShortest, 0};
}

/// The first error met while loading or validating a system. `message` names the offending token.
struct Diagnostic {
  static constexpr std::size_t kMaxMessage = 191;  ///< longer messages are cut with "..."
  static constexpr std::size_t kMaxNumbers = 4;    ///< numbers one message can carry
  static constexpr char kNumberMark = '#';         ///< stands for a number in a set() format
  SourceLocation where{};                          ///< position of the offending token
  std::array<char, kMaxMessage + 1> text{};        ///< NUL-terminated message, no FILE:LINE prefix
  std::uint16_t length = 0;                        ///< characters in `text`
  bool cut = false;                                ///< `text` was cut and ends in "..."
  std::uint8_t number_count = 0;                   ///< entries of `numbers` in use
  std::array<MessageNumber, kMaxNumbers> numbers{};  ///< numbers still to write in, in order

  /// The message without location, e.g. "unknown term 'hihg' of input 'stiffness'"; a number
  /// not yet written in shows as '#'.
  [[nodiscard]] std::string_view message() const { return {text.data(), length}; }
  /// Replace the message (printf-style; truncated with "..." at kMaxMessage; no heap). The
  /// format takes no floating-point conversion: numbers go through the overload below.
  void set(SourceLocation at, const char* format, ...) __attribute__((format(printf, 3, 4)));
  /// Replace the message with one that carries `values` (at most kMaxNumbers): the format holds
  /// one kNumberMark for each, in order, and no other; its other conversions are printf's.
  void set(SourceLocation at, std::initializer_list<MessageNumber> values, const char* format, ...)
      __attribute__((format(printf, 4, 5)));
};

}  // namespace stiffis::fuzzy
