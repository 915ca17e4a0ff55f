#include "rule_file.h"

#include <stiffis/text/diagnostic.h>

#include "args.h"
#include "hostio/read_file.h"
#include "rule_writer.h"
#include "source_excerpt.h"

namespace stiffis::cli {

ruleformat::RuleFormat rule_format_for(const std::string& path) {
  const ruleformat::RuleFormat f = ruleformat::format_of(path);
  if (f == ruleformat::RuleFormat::kUnknown) {
    throw UsageError(path + ": unknown rule-file extension (expected .fcl or .fis)");
  }
  return f;
}

std::string read_file(const std::string& path) {
  std::string text;
  std::string reason;
  if (!hostio::read_file(path, hostio::kRuleFileLimit, text, reason)) {
    throw RuleFileError(path + ": error: cannot read: " + reason + "\n");
  }
  return text;
}

std::string format_located(const std::string& path, std::string_view text,
                           fuzzy::SourceLocation where, std::string_view severity,
                           std::string_view message, bool excerpt) {
  // Built with append() only: GCC 12 reports a false -Wrestrict on `"x" + std::string` chains.
  std::string out = path;
  if (where.line > 0) {
    out.append(":").append(std::to_string(where.line));
    if (where.column > 0) out.append(":").append(std::to_string(where.column));
  }
  out.append(": ").append(severity).append(": ").append(message).append("\n");
  if (excerpt) out.append(source_excerpt(text, where));
  return out;
}

RuleFile load_rule_file(const std::string& path) {
  (void)rule_format_for(path);  // an unknown extension is a usage error before any read
  return load_rule_text(path, read_file(path));
}

RuleFile load_rule_text(const std::string& path, std::string text) {
  RuleFile file;
  file.path = path;
  file.format = rule_format_for(path);
  file.text = std::move(text);
  file.system = std::make_unique<fuzzy::System>();
  fuzzy::Diagnostic error;
  if (!ruleformat::load(file.format, file.text, *file.system, error)) {
    text::render_numbers(error);
    throw RuleFileError(format_located(path, file.text, error.where, "error", error.message(),
                                       /*excerpt=*/true));
  }
  return file;
}

std::string write_rules(const RuleFile& in, ruleformat::RuleFormat format,
                        const std::string& path_for_messages) {
  std::string text;
  fuzzy::Diagnostic error;
  if (!write_rule_text(in.text, *in.system, format, text, error)) {
    text::render_numbers(error);
    throw RuleFileError(path_for_messages + ": error: " + std::string(error.message()) + "\n");
  }
  return text;
}

}  // namespace stiffis::cli
