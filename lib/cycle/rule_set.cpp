#include "cycle/rule_set.h"

#include <cstdio>

namespace stiffis::cycle {
namespace {

using canproto::StabilityClass;

// Class named by a term, if its name is one of the recognised spellings.
bool class_by_name(const fuzzy::Name& name, StabilityClass& out) {
  if (name.equals("less") || name.equals("low")) {
    out = StabilityClass::kLess;
    return true;
  }
  if (name.equals("moderate") || name.equals("medium")) {
    out = StabilityClass::kModerate;
    return true;
  }
  if (name.equals("high")) {
    out = StabilityClass::kHigh;
    return true;
  }
  return false;
}

bool assign_classes(const fuzzy::OutputVariable& output, RuleSet& rules) {
  bool all_named = output.term_count > 0;
  for (std::uint8_t t = 0; t < output.term_count && all_named; ++t) {
    all_named = class_by_name(output.terms[t].name, rules.term_class[t]);
  }
  if (all_named) return true;
  if (output.term_count != 3) return false;
  rules.term_class[0] = StabilityClass::kLess;
  rules.term_class[1] = StabilityClass::kModerate;
  rules.term_class[2] = StabilityClass::kHigh;
  return true;
}

}  // namespace

bool bind_rules(std::span<const Binding> bindings, std::string_view stability_output,
                RuleSet& rules, BindReport& report) {
  report = {};
  const fuzzy::System& system = rules.system;
  std::array<bool, fuzzy::kMaxInputs> bound{};
  for (std::size_t b = 0; b < bindings.size(); ++b) {
    const int input = system.find_input(bindings[b].input_name);
    if (input < 0) {
      report = {BindError::kUnknownInput, static_cast<std::uint8_t>(b), 0};
      return false;
    }
    const auto index = static_cast<std::size_t>(input);
    if (bound[index]) {
      report = {BindError::kDuplicateBinding, static_cast<std::uint8_t>(b), 0};
      return false;
    }
    bound[index] = true;
    rules.input_quantity[index] = bindings[b].quantity;
  }
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    if (!bound[i]) {
      report = {BindError::kUnboundInput, 0, i};
      return false;
    }
  }
  const int output = system.find_output(stability_output);
  if (output < 0) {
    report.error = BindError::kUnknownOutput;
    return false;
  }
  rules.stability_output = static_cast<std::uint8_t>(output);
  if (!assign_classes(system.outputs[static_cast<std::size_t>(output)], rules)) {
    report.error = BindError::kNoStabilityClasses;
    return false;
  }
  return true;
}

int format_bind_error(const BindReport& report, std::span<const Binding> bindings,
                      std::string_view stability_output, const RuleSet& rules, char* buffer,
                      std::size_t buffer_size) {
  const auto binding_name = [&](std::uint8_t b) {
    return b < bindings.size() ? bindings[b].input_name : std::string_view{"?"};
  };
  const auto as_int = [](std::size_t n) { return static_cast<int>(n); };
  switch (report.error) {
    case BindError::kNone:
      return std::snprintf(buffer, buffer_size, "no error");
    case BindError::kUnknownInput: {
      const auto name = binding_name(report.binding);
      return std::snprintf(buffer, buffer_size,
                           "input.%.*s is bound, but the rule file has no input '%.*s'",
                           as_int(name.size()), name.data(), as_int(name.size()), name.data());
    }
    case BindError::kDuplicateBinding: {
      const auto name = binding_name(report.binding);
      return std::snprintf(buffer, buffer_size, "rule file input '%.*s' is bound twice",
                           as_int(name.size()), name.data());
    }
    case BindError::kUnboundInput: {
      const auto name = rules.system.inputs[report.input].name.view();
      return std::snprintf(buffer, buffer_size,
                           "rule file input '%.*s' is not bound to a quantity (add input.%.*s = "
                           "QUANTITY to the config)",
                           as_int(name.size()), name.data(), as_int(name.size()), name.data());
    }
    case BindError::kUnknownOutput:
      return std::snprintf(buffer, buffer_size,
                           "the rule file has no output '%.*s' (set stability_output)",
                           as_int(stability_output.size()), stability_output.data());
    case BindError::kNoStabilityClasses:
      return std::snprintf(buffer, buffer_size,
                           "output '%.*s' needs terms named less/moderate/high (or exactly three "
                           "terms, lowest first) for the STATUS stability class",
                           as_int(stability_output.size()), stability_output.data());
  }
  return std::snprintf(buffer, buffer_size, "unknown bind error");
}

}  // namespace stiffis::cycle
