#pragma once
// Numbers as text: the shortest round-trip form the rule-file writers use, and a diagnostic's
// number in the printf style its message stands for.
// Contract: no heap, no locale (the "C" one), no OS calls, no exceptions; re-entrant; O(1).

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace stiffis::ruleformat {

/// Characters format_scalar() may write, NUL excluded.
inline constexpr std::size_t kMaxScalarChars = 32;

/// Shortest decimal text that reads back to exactly `value` (std::to_chars), e.g. "271.78".
/// Writes at most kMaxScalarChars characters plus a NUL; returns the text.
std::string_view format_scalar(fuzzy::Scalar value, char (&buffer)[kMaxScalarChars + 1]);

}  // namespace stiffis::ruleformat

namespace stiffis::text {

/// Characters format_number() may write, NUL excluded: "%.0f" of -1.8e308 takes 310.
inline constexpr std::size_t kMaxNumberChars = 320;

/// `number` in its style (printf's "%.17g", "%g", "%.0f", or format_scalar()), NUL-terminated
/// in `buffer` (kMaxNumberChars + 1 holds any); returns the text, cut to fit a smaller buffer.
std::string_view format_number(const fuzzy::MessageNumber& number, std::span<char> buffer);

}  // namespace stiffis::text
