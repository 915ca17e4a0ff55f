#include <stiffis/text/bind_error.h>

#include <cstdio>

namespace stiffis::cycle {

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
                           "terms at distinct centroids) for the STATUS stability class",
                           as_int(stability_output.size()), stability_output.data());
    case BindError::kClassOrderDisagrees:
      return std::snprintf(buffer, buffer_size,
                           "output '%.*s': its term names (less/moderate/high) do not rise with "
                           "the terms' centroids, so STATUS would publish inverted classes",
                           as_int(stability_output.size()), stability_output.data());
    case BindError::kNoRules:
      return std::snprintf(buffer, buffer_size,
                           "the rule file has no rules: every answer would be the default");
    case BindError::kDefaultOutsideRange: {
      const fuzzy::OutputVariable& out = rules.system.outputs[report.output];
      const auto name = out.name.view();
      return std::snprintf(buffer, buffer_size,
                           "output '%.*s': DEFAULT %.17g is outside its range [%.17g, %.17g]",
                           as_int(name.size()), name.data(), static_cast<double>(out.default_value),
                           static_cast<double>(out.range.min), static_cast<double>(out.range.max));
    }
  }
  return std::snprintf(buffer, buffer_size, "unknown bind error");
}

}  // namespace stiffis::cycle
