#include <stiffis/cycle/rule_set.h>

#include <cstdio>

#include <stiffis/fuzzy/term_centroid.h>

namespace stiffis::cycle {
namespace {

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

// Terms ranked by centroid, lowest first: rank[k] is the k-th lowest term. False when two terms
// cannot be told apart (equal centroids, or no area in the range).
bool rank_by_centroid(const fuzzy::System& system, const fuzzy::OutputVariable& output,
                      std::array<std::uint8_t, fuzzy::kMaxTermsPerVariable>& rank) {
  std::array<fuzzy::Scalar, fuzzy::kMaxTermsPerVariable> centroid{};
  for (std::uint8_t t = 0; t < output.term_count; ++t) {
    if (!fuzzy::term_centroid(system, output, t, centroid[t])) return false;
    rank[t] = t;
  }
  // Insertion sort: at most kMaxTermsPerVariable terms.
  for (std::size_t i = 1; i < output.term_count; ++i) {
    for (std::size_t j = i; j > 0 && centroid[rank[j]] < centroid[rank[j - 1]]; --j) {
      const std::uint8_t swap = rank[j];
      rank[j] = rank[j - 1];
      rank[j - 1] = swap;
    }
  }
  for (std::size_t i = 1; i < output.term_count; ++i) {
    if (!(centroid[rank[i - 1]] < centroid[rank[i]])) return false;
  }
  return true;
}

// Classes by name when every term has a class name, else (exactly three terms) by centroid, so
// the declaration order never decides. Named classes must rise with the centroids: a "high"
// term below a "less" one would publish inverted classes.
BindError assign_classes(const fuzzy::System& system, const fuzzy::OutputVariable& output,
                         RuleSet& rules) {
  std::array<std::uint8_t, fuzzy::kMaxTermsPerVariable> rank{};
  const bool ranked = rank_by_centroid(system, output, rank);
  bool all_named = output.term_count > 0;
  for (std::uint8_t t = 0; t < output.term_count && all_named; ++t) {
    all_named = class_by_name(output.terms[t].name, rules.term_class[t]);
  }
  if (all_named) {
    if (!ranked) return BindError::kClassOrderDisagrees;
    for (std::size_t i = 1; i < output.term_count; ++i) {
      if (rules.term_class[rank[i]] < rules.term_class[rank[i - 1]]) {
        return BindError::kClassOrderDisagrees;
      }
    }
    return BindError::kNone;
  }
  if (output.term_count != 3 || !ranked) return BindError::kNoStabilityClasses;
  rules.term_class[rank[0]] = StabilityClass::kLess;
  rules.term_class[rank[1]] = StabilityClass::kModerate;
  rules.term_class[rank[2]] = StabilityClass::kHigh;
  return BindError::kNone;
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
  // A file `check` only warns about, but the cycle cannot run: every answer would be a default.
  if (system.rule_count == 0) {
    report.error = BindError::kNoRules;
    return false;
  }
  for (std::uint8_t o = 0; o < system.output_count; ++o) {
    const fuzzy::OutputVariable& out = system.outputs[o];
    if (out.default_policy == fuzzy::DefaultPolicy::kValue &&
        !(out.default_value >= out.range.min && out.default_value <= out.range.max)) {
      report.error = BindError::kDefaultOutsideRange;
      report.output = o;
      return false;
    }
  }
  rules.stability_output = static_cast<std::uint8_t>(output);
  report.error = assign_classes(system, system.outputs[static_cast<std::size_t>(output)], rules);
  return report.error == BindError::kNone;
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
