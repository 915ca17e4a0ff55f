#pragma once
// Small text helpers shared by the readers and writers: case-insensitive comparison, number
// parsing and shortest round-trip number formatting.
// Contract of every function here: no heap, no locale, no OS calls, no exceptions; re-entrant
// (no state); cost linear in the text given (or O(1)); errors as each function says.

#include <stiffis/fuzzy/capacity.h>
#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace stiffis::ruleformat {

/// Largest text the readers take: SourceLocation holds lines and columns in 32 bits, so a longer
/// text could report a wrapped (wrong) place. Far above any rule file (hosts cap them lower).
inline constexpr std::size_t kMaxRuleTextBytes = 0xFFFF'FFFEu;

/// False, with a message and no location, when `text` is longer than kMaxRuleTextBytes.
[[nodiscard]] bool text_size_fits(std::string_view text, fuzzy::Diagnostic& error);

/// Case-insensitive ASCII equality (FCL keywords and .fis keys are case-insensitive).
[[nodiscard]] bool iequals(std::string_view a, std::string_view b);

/// `one` when `count` is 1, else `many`: messages say "1 rule", "2 rules", "0 rules".
[[nodiscard]] constexpr const char* plural(std::size_t count, const char* one, const char* many) {
  return count == 1 ? one : many;
}

/// The FCL word(s) of a hedge ("very very"), or an empty view for none. The view is of a
/// string literal (NUL-terminated when not empty).
[[nodiscard]] std::string_view hedge_keyword(fuzzy::Hedge h);

/// text[start, start + length), clamped to `text`: std::string_view::substr without its
/// out_of_range path, which the core (built without exceptions) must not pull in.
[[nodiscard]] constexpr std::string_view slice(std::string_view text, std::size_t start,
                                               std::size_t length = std::string_view::npos) {
  if (start > text.size()) start = text.size();
  const std::size_t rest = text.size() - start;
  return {text.data() + start, length < rest ? length : rest};
}

/// `text` without a leading UTF-8 byte order mark (Windows editors write one). The readers take
/// the text after it, so columns on line 1 count as an editor shows them.
[[nodiscard]] constexpr std::string_view without_bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return slice(text, 0, kBom.size()) == kBom ? slice(text, kBom.size()) : text;
}

/// What parse_number() made of a text.
enum class NumberStatus : std::uint8_t {
  kOk,         ///< one finite number
  kMalformed,  ///< not a decimal number
  kUnderflow,  ///< a decimal number whose magnitude is below the smallest double (1e-400)
  kOverflow,   ///< a decimal number whose magnitude is above the largest double (1e400)
};

/// Parse all of `text` as a decimal number (optional sign, fraction, exponent; no hex, no
/// inf/nan); `value` is written only on kOk. A zero mantissa ("0e-999") is 0, not underflow.
[[nodiscard]] NumberStatus parse_number(std::string_view text, fuzzy::Scalar& value);

/// parse_number() == kOk.
[[nodiscard]] bool parse_scalar(std::string_view text, fuzzy::Scalar& value);

/// `what` 'TEXT' is malformed / out of range (underflow|overflow, with the double's limit) into
/// `error` at `at`; `what` is the reader's word, e.g. "number".
void set_number_error(fuzzy::Diagnostic& error, fuzzy::SourceLocation at, std::string_view text,
                      NumberStatus status);

}  // namespace stiffis::ruleformat
