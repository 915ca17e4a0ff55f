#include <stiffis/ruleformat/ruleformat.h>

#include <cinttypes>
#include <cstdio>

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

std::string_view format_diagnostic(std::string_view file_name, const fuzzy::Diagnostic& error,
                                   std::span<char> buffer) {
  if (buffer.empty()) return {};
  const std::string_view message = error.message();
  int written = 0;
  if (error.where.line != 0) {
    written =
        std::snprintf(buffer.data(), buffer.size(), "%.*s:%" PRIu32 ":%" PRIu32 ": error: %.*s",
                      static_cast<int>(file_name.size()), file_name.data(), error.where.line,
                      error.where.column, static_cast<int>(message.size()), message.data());
  } else {
    written = std::snprintf(buffer.data(), buffer.size(), "%.*s: error: %.*s",
                            static_cast<int>(file_name.size()), file_name.data(),
                            static_cast<int>(message.size()), message.data());
  }
  if (written < 0) {
    buffer[0] = '\0';
    return {buffer.data(), 0};
  }
  const std::size_t length = static_cast<std::size_t>(written) < buffer.size()
                                 ? static_cast<std::size_t>(written)
                                 : buffer.size() - 1;
  return {buffer.data(), length};
}

}  // namespace stiffis::ruleformat
