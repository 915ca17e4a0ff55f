#pragma once
// A built-in 5 x 9 bitmap font (7 rows above the baseline, 2 below) for the PNG backend, so that
// PNG figures carry their labels without a font library. Printable ASCII letters, digits and
// the punctuation plots need; other characters draw as a hollow box.

#include <array>
#include <cstdint>

namespace stiffis::cli::plot {

inline constexpr int kGlyphColumns = 5;  ///< glyph width in font pixels
inline constexpr int kGlyphRows = 9;     ///< glyph height in font pixels (row 7 is below baseline)
inline constexpr int kGlyphAscent = 7;   ///< rows above the baseline
inline constexpr int kGlyphAdvance = 6;  ///< font pixels from one character to the next

/// Rows of `c` top to bottom; bit 4 is the leftmost column.
[[nodiscard]] const std::array<std::uint8_t, kGlyphRows>& glyph(char c);

}  // namespace stiffis::cli::plot
