#pragma once
// Small text helpers shared by the readers and writers: case-insensitive comparison, number
// parsing and shortest round-trip number formatting. No heap, no locale, no OS calls.

#include <cstddef>
#include <string_view>

#include "fuzzy/capacity.h"
#include "fuzzy/system.h"

namespace stiffis::ruleformat {

/// Case-insensitive ASCII equality (FCL keywords and .fis keys are case-insensitive).
[[nodiscard]] bool iequals(std::string_view a, std::string_view b);

/// The FCL words of a hedge followed by a blank ("very very "), or "" for none.
[[nodiscard]] const char* hedge_keyword(fuzzy::Hedge h);

/// text[start, start + length), clamped to `text`: std::string_view::substr without its
/// out_of_range path, which the core (built without exceptions) must not pull in.
[[nodiscard]] constexpr std::string_view slice(std::string_view text, std::size_t start,
                                               std::size_t length = std::string_view::npos) {
  if (start > text.size()) start = text.size();
  const std::size_t rest = text.size() - start;
  return {text.data() + start, length < rest ? length : rest};
}

/// Parse all of `text` as a decimal number (optional sign, fraction, exponent; no hex, no
/// inf/nan). False when `text` is not exactly one finite number.
[[nodiscard]] bool parse_scalar(std::string_view text, fuzzy::Scalar& value);

/// Characters format_scalar() may write, NUL excluded.
inline constexpr std::size_t kMaxScalarChars = 32;

/// Shortest decimal text that reads back to exactly `value` (std::to_chars), e.g. "271.78".
/// Writes at most kMaxScalarChars characters plus a NUL; returns the text.
std::string_view format_scalar(fuzzy::Scalar value, char (&buffer)[kMaxScalarChars + 1]);

}  // namespace stiffis::ruleformat
