#include <stiffis/ruleformat/ruleformat.h>

#include <stiffis/ruleformat/text.h>

namespace stiffis::ruleformat {

RuleFormat format_of(std::string_view file_name) {
  const std::size_t dot = file_name.rfind('.');
  if (dot == std::string_view::npos) return RuleFormat::kUnknown;
  const std::string_view extension = slice(file_name, dot + 1);
  if (iequals(extension, "fcl")) return RuleFormat::kFcl;
  if (iequals(extension, "fis")) return RuleFormat::kFis;
  return RuleFormat::kUnknown;
}

bool load(RuleFormat format, std::string_view text, fuzzy::System& out, fuzzy::Diagnostic& error) {
  switch (format) {
    case RuleFormat::kFcl:
      return load_fcl(text, out, error);
    case RuleFormat::kFis:
      return load_fis(text, out, error);
    case RuleFormat::kUnknown:
      break;
  }
  error.set({}, "unknown rule file format: expected a .fcl or .fis file name");
  return false;
}

}  // namespace stiffis::ruleformat
