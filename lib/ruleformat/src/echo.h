#pragma once
// Source text quoted in a message (a token, name, key or value), cut and made visible: a 50 MB
// line or a 100 kB number must not flood a diagnostic, and a control byte must not hide the rest
// of it or garble a terminal. No heap: the text lives in the returned value.

#include <array>
#include <cstddef>
#include <string_view>

namespace stiffis::ruleformat {

/// Bytes of source a message quotes before it cuts with "...": every real name, key and number
/// fits (names hold at most fuzzy::kMaxNameLength), and a message keeps room for its own words.
inline constexpr std::size_t kMaxEchoChars = 40;

/// `source` cut to kMaxEchoChars bytes plus "..." when longer, with bytes outside printable ASCII
/// written as \xNN, NUL-terminated.
struct Echo {
  /// Worst case: every byte as \xNN, "...", NUL, and two quotes for a caller that adds them.
  std::array<char, 4 * kMaxEchoChars + 6> text{};
  [[nodiscard]] const char* c_str() const { return text.data(); }
};

/// The quotable form of `source` (see Echo).
[[nodiscard]] Echo echo(std::string_view source);

}  // namespace stiffis::ruleformat
