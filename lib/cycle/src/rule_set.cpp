#include <stiffis/cycle/rule_set.h>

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

}  // namespace stiffis::cycle
