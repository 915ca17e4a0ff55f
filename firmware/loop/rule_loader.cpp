#include "loop/rule_loader.h"

#include <array>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/bind_error.h>
#include <stiffis/text/diagnostic.h>
#include "hostio/read_file.h"

namespace stiffis::firmware {

namespace {

std::string located(std::string_view file, std::uint32_t line, std::uint32_t column = 0) {
  std::string out(file);
  if (line != 0) out.append(":").append(std::to_string(line));
  if (line != 0 && column != 0) out.append(":").append(std::to_string(column));
  return out;
}

std::string located(std::string_view file, fuzzy::SourceLocation where) {
  return located(file, where.line, where.column);
}

std::uint32_t line_of_binding(const RuleBindings& bindings, std::size_t index) {
  return index < bindings.binding_lines.size() ? bindings.binding_lines[index] : 0;
}

// "<where the mistake is>: error: <message>; <the other file>".
std::string bind_error_text(const std::string& path, const RuleBindings& bindings,
                            const cycle::BindReport& report, const cycle::RuleSet& rules,
                            const char* message) {
  const std::string config =
      bindings.config_file.empty() ? std::string("the config") : std::string(bindings.config_file);
  std::string place;
  bool in_config = false;
  switch (report.error) {
    case cycle::BindError::kUnknownInput:
    case cycle::BindError::kDuplicateBinding:
      place = located(config, line_of_binding(bindings, report.binding));
      in_config = true;
      break;
    case cycle::BindError::kUnknownOutput:
      place = located(config, bindings.stability_output_line);
      in_config = true;
      break;
    case cycle::BindError::kUnboundInput:
      place = located(path, rules.system.inputs[report.input].where);
      break;
    case cycle::BindError::kNoStabilityClasses:
    case cycle::BindError::kClassOrderDisagrees:
      place = located(path, rules.system.outputs[rules.stability_output].where);
      break;
    case cycle::BindError::kDefaultOutsideRange:
      place = located(path, rules.system.outputs[report.output].where);
      break;
    case cycle::BindError::kNoRules:
    case cycle::BindError::kNone:
      place = path;
      break;
  }
  std::string out = place;
  out.append(": error: ").append(message);
  if (in_config) {
    out.append("; rule file ").append(path);
  } else if (report.error == cycle::BindError::kNoStabilityClasses ||
             report.error == cycle::BindError::kClassOrderDisagrees) {
    out.append("; stability_output set at ")
        .append(located(config, bindings.stability_output_line));
  } else {
    out.append("; config ").append(config);
  }
  return out;
}

bool read_rule_file(const std::string& path, std::string& text, std::string& error) {
  std::string reason;
  if (hostio::read_file(path, hostio::kRuleFileLimit, text, reason)) return true;
  error.assign(path).append(": error: cannot read rule file: ").append(reason);
  return false;
}

}  // namespace

bool load_rule_text(const std::string& path, std::string_view text, const RuleBindings& bindings,
                    cycle::RuleSet& out, std::string& error) {
  fuzzy::Diagnostic diagnostic;
  const ruleformat::RuleFormat format = ruleformat::format_of(path);
  std::array<char, 512> buffer{};
  if (!ruleformat::load(format, text, out.system, diagnostic)) {
    error = std::string(ruleformat::format_diagnostic(path, diagnostic, buffer));
    return false;
  }
  cycle::BindReport report;
  if (!cycle::bind_rules(bindings.bindings, bindings.stability_output, out, report)) {
    cycle::format_bind_error(report, bindings.bindings, bindings.stability_output, out,
                             buffer.data(), buffer.size());
    error = bind_error_text(path, bindings, report, out, buffer.data());
    return false;
  }
  return true;
}

bool load_rule_set(const std::string& path, const RuleBindings& bindings, cycle::RuleSet& out,
                   std::string& error) {
  std::string text;
  return read_rule_file(path, text, error) && load_rule_text(path, text, bindings, out, error);
}

bool reload_rule_text(const std::string& path, std::string_view text, const RuleBindings& bindings,
                      cycle::RuleSet& staging, RuleExchange& exchange, std::string& error) {
  if (!load_rule_text(path, text, bindings, staging, error)) return false;
  exchange.spare() = staging;
  exchange.publish();
  return true;
}

bool reload_rule_set(const std::string& path, const RuleBindings& bindings, cycle::RuleSet& staging,
                     RuleExchange& exchange, std::string& error) {
  std::string text;
  return read_rule_file(path, text, error) &&
         reload_rule_text(path, text, bindings, staging, exchange, error);
}

}  // namespace stiffis::firmware
