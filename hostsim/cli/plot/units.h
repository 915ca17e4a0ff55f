#pragma once
// Units for axis labels. A rule file may state a variable's unit in a comment on the line that
// declares it (FCL VAR_INPUT / VAR_OUTPUT), after the word `unit:` up to `;`, `,` or the end of
// the comment:
//     stiffness : REAL;  (* unit: N/mm; the study prints "mm" *)
// or anywhere, naming the variable (also in a .fis `%` comment line):
//     (* unit stiffness: N/mm *)        % unit stiffness: N/mm
// `stiffis surface --units NAME=UNIT` overrides both.

#include <map>
#include <string>
#include <string_view>

#include <stiffis/fuzzy/system.h>

namespace stiffis::cli::plot {

/// Variable name (lower case) -> unit, from the comments of `text` (FCL or .fis).
[[nodiscard]] std::map<std::string, std::string> units_from_comments(std::string_view text,
                                                                     const fuzzy::System& system);

/// "name (unit)" or "name" when the unit is empty or unknown; looks `name` up case-insensitively.
[[nodiscard]] std::string axis_label(const std::string& name,
                                     const std::map<std::string, std::string>& units);

/// ASCII lower case.
[[nodiscard]] std::string lower(std::string_view s);

}  // namespace stiffis::cli::plot
