#include <stiffis/ruleformat/units.h>

#include "echo.h"

namespace stiffis::ruleformat {

const char* unit_problem(std::string_view unit) {
  if (unit.empty()) return nullptr;
  if (unit.size() > kMaxUnitChars) return "it is longer than 32 characters";
  if (unit.front() == ' ' || unit.back() == ' ') return "it begins or ends with a blank";
  for (const char c : unit) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) return "it holds a control character";
    if (c == ';' || c == ',') return "';' and ',' end a unit in a comment";
  }
  if (unit.find("*)") != std::string_view::npos || unit.find("*/") != std::string_view::npos) {
    return "it would close the comment";
  }
  return nullptr;
}

bool units_writable(const fuzzy::System& system, const VariableUnits& units,
                    fuzzy::Diagnostic& error) {
  auto check = [&](std::string_view unit, const fuzzy::Name& name, fuzzy::SourceLocation where) {
    const char* problem = unit_problem(unit);
    if (problem == nullptr) return true;
    error.set(where, "unit '%s' of '%s' cannot be written: %s", echo(unit).c_str(),
              name.text.data(), problem);
    return false;
  };
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    if (!check(units.inputs[i], system.inputs[i].name, system.inputs[i].where)) return false;
  }
  for (std::uint8_t o = 0; o < system.output_count; ++o) {
    if (!check(units.outputs[o], system.outputs[o].name, system.outputs[o].where)) return false;
  }
  return true;
}

}  // namespace stiffis::ruleformat
