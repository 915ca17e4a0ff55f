#pragma once
// A load-time error, compiler style: `FILE:LINE:COL: error: message`. Fixed size, no heap: a
// plain value the caller owns; set() writes only that object (O(message length)), so distinct
// Diagnostics may be filled from different threads.

#include <array>
#include <cstdint>
#include <string_view>

namespace stiffis::fuzzy {

/// Where a construct stands in its rule file (1-based; 0 means "not from a file").
struct SourceLocation {
  std::uint32_t line = 0;    ///< 1-based line
  std::uint32_t column = 0;  ///< 1-based column, in bytes
};

/// The first error met while loading or validating a system. `message` names the offending token.
struct Diagnostic {
  static constexpr std::size_t kMaxMessage = 191;  ///< longer messages are cut with "..."
  SourceLocation where{};                          ///< position of the offending token
  std::array<char, kMaxMessage + 1> text{};        ///< NUL-terminated message, no FILE:LINE prefix
  std::uint16_t length = 0;                        ///< characters in `text`

  /// The message without location, e.g. "unknown term 'hihg' of input 'stiffness'".
  [[nodiscard]] std::string_view message() const { return {text.data(), length}; }
  /// Replace the message (printf-style; truncated with "..." at kMaxMessage; no heap).
  void set(SourceLocation at, const char* format, ...) __attribute__((format(printf, 3, 4)));
};

}  // namespace stiffis::fuzzy
