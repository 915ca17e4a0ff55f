#include <stiffis/text/rule_writer.h>

namespace stiffis::ruleformat {

bool write(RuleFormat format, const fuzzy::System& system, TextSink& sink,
           fuzzy::Diagnostic& error) {
  return write(format, system, sink, error, VariableUnits{});
}

bool write(RuleFormat format, const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error,
           const VariableUnits& units) {
  switch (format) {
    case RuleFormat::kFcl:
      return write_fcl(system, sink, error, units);
    case RuleFormat::kFis:
      return write_fis(system, sink, error, units);
    case RuleFormat::kUnknown:
      break;
  }
  error.set({}, "unknown rule file format: expected a .fcl or .fis file name");
  return false;
}

}  // namespace stiffis::ruleformat
