#include "rule_writer.h"

#include <map>

#include "plot/units.h"

namespace stiffis::cli {

namespace {

// The ruleformat writers' sink over a growing string (the host side may allocate).
bool append_to_string(void* context, std::string_view text) {
  static_cast<std::string*>(context)->append(text);
  return true;
}

}  // namespace

bool write_rule_text(std::string_view source_text, const fuzzy::System& system,
                     ruleformat::RuleFormat format, std::string& out, fuzzy::Diagnostic& error) {
  const std::map<std::string, std::string> unit_of = plot::units_from_comments(source_text, system);
  ruleformat::VariableUnits units;
  const auto unit = [&](const fuzzy::Name& name) -> std::string_view {
    const auto found = unit_of.find(plot::lower(name.view()));
    return found == unit_of.end() ? std::string_view() : std::string_view(found->second);
  };
  for (std::size_t i = 0; i < system.input_count; ++i)
    units.inputs[i] = unit(system.inputs[i].name);
  for (std::size_t o = 0; o < system.output_count; ++o) {
    units.outputs[o] = unit(system.outputs[o].name);
  }
  out.clear();
  ruleformat::TextSink sink(append_to_string, &out);
  return ruleformat::write(format, system, sink, error, units);
}

}  // namespace stiffis::cli
