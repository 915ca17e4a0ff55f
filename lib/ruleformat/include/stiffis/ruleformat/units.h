#pragma once
// Units of a System's variables, for the writers to carry across a conversion. fuzzy::System has
// no unit: rule files state units in comments, which `stiffis surface` reads for its axis labels
// (hostsim/cli/plot/units.h), and a reader drops comments. Given the units, the writers put them
// back where both formats keep them and surface finds them:
//   FCL   on the declaration line:   stiffness : REAL; (* unit: N/mm *)
//   .fis  a comment line after Name:  % unit stiffness: N/mm
// MATLAB's readfis skips lines that start with '%' (its nextline helper), the .fis reader here
// skips them, and fuzzylite's FisImporter accepts them too (checked with fuzzylite 6.0).
// Contract: no heap (views into the caller's text), no OS calls, re-entrant; unit_problem() is
// linear in the unit, units_writable() in the number of variables times kMaxUnitChars.

#include <stiffis/fuzzy/capacity.h>
#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>

#include <array>
#include <string_view>

namespace stiffis::ruleformat {

/// Longest unit the writers take: longer is not a unit but a sentence.
inline constexpr std::size_t kMaxUnitChars = 32;

/// One unit per variable, by index; an empty view is "no unit". Views: the caller's text must
/// outlive the write.
struct VariableUnits {
  std::array<std::string_view, fuzzy::kMaxInputs> inputs{};    ///< unit of inputs[i]
  std::array<std::string_view, fuzzy::kMaxOutputs> outputs{};  ///< unit of outputs[o]
};

/// Why `unit` cannot be written so that surface reads it back whole (it holds a line break or
/// other control byte, ';' or ',' which end a unit, a comment closer "*)" or "*/", blanks at an
/// end, or is longer than kMaxUnitChars), or nullptr when it can.
[[nodiscard]] const char* unit_problem(std::string_view unit);

/// False, with `error` at the variable naming the unit and unit_problem(), when a unit of
/// `units` cannot be written; the writers check this before they write anything.
[[nodiscard]] bool units_writable(const fuzzy::System& system, const VariableUnits& units,
                                  fuzzy::Diagnostic& error);

}  // namespace stiffis::ruleformat
