#pragma once
// Whether a diagnostic's location can be shown: line 0 means "no location" (column 0 too);
// otherwise the line exists (lines are split at '\n' only, so a text ending in '\n' has an empty
// last line) and the column is at most one past that line's last byte (end of line or file).
// Shared by the fuzz targets and the unit tests that pin the cases the fuzzer found.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>

namespace stiffis::fuzz {

[[nodiscard]] inline bool location_within_input(std::string_view text,
                                                fuzzy::SourceLocation where) {
  if (where.line == 0) return where.column == 0;
  if (where.column == 0) return false;
  std::size_t start = 0;
  for (std::uint32_t line = 1; line < where.line; ++line) {
    const std::size_t newline = text.find('\n', start);
    if (newline == std::string_view::npos) return false;
    start = newline + 1;
  }
  std::size_t end = text.find('\n', start);
  if (end == std::string_view::npos) end = text.size();
  return where.column <= end - start + 1;
}

}  // namespace stiffis::fuzz
