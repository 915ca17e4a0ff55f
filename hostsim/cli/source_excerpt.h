#pragma once
// The source line under a diagnostic, with a caret under the column:
//
//      12 |   RULE 3 : IF stiffness IS hihg THEN stability IS less;
//         |                            ^
//
// The line is shown as it is, except that what a terminal would hide or garble is made visible
// (control bytes, invalid UTF-8 as \xNN) and a long line is cut to a window around the column
// (kMaxExcerptChars, "..." where cut); the caret stays under the byte the column names.

#include <cstddef>
#include <string>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>

namespace stiffis::cli {

/// Characters of a source line an excerpt shows: a 50 MB line (minified or binary input) must not
/// be echoed whole; 80 is a terminal's width, and a window around the column keeps the cause.
inline constexpr std::size_t kMaxExcerptChars = 80;

/// The two excerpt lines (each ending in '\n') for `where` in `text`; "" when the line does not
/// exist or is empty. Lines are split at '\n'; a CR before it and a UTF-8 BOM are not shown.
[[nodiscard]] std::string source_excerpt(std::string_view text, fuzzy::SourceLocation where);

}  // namespace stiffis::cli
