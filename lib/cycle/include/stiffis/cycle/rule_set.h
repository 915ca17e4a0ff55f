#pragma once
// A fuzzy System ready for the cycle: which kernel quantity feeds each of its inputs, which of its
// outputs is the published stability, and which of that output's terms is which stability
// class (less / moderate / high). Built once per (re)load, off the cycle, then read-only.
//
//   cycle::RuleSet rules;                      // large (a whole fuzzy::System): static or heap
//   ...fill rules.system with a ruleformat loader...
//   cycle::BindReport report;
//   if (!cycle::bind_rules(bindings, "stability", rules, report)) { format_bind_error(...); }
//   // format_bind_error(), the message, is in stiffis::text (stiffis/text/bind_error.h)
//
// Cost: bind_rules() is O(inputs x bindings + terms x term vertices). Memory: no heap; RuleSet is a
// large caller-owned value (a whole fuzzy::System). Errors: bind_rules() returns false and says why
// in BindReport; `rules` may be partly written then and must not be used. Re-entrant (writes only
// its arguments); a bound RuleSet is read-only and may be shared between threads.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include <stiffis/cycle/input_binding.h>
#include <stiffis/cycle/stability_class.h>
#include <stiffis/fuzzy/system.h>

namespace stiffis::cycle {

/// "fuzzy input NAME receives QUANTITY" (the config's `input.NAME = QUANTITY`).
struct Binding {
  std::string_view input_name;                      ///< fuzzy input variable (case-insensitive)
  Quantity quantity = Quantity::kWorkingStiffness;  ///< what it receives each cycle
};

/// The rules of one generation, as the cycle consumes them (the Model side; read-only).
struct RuleSet {
  fuzzy::System system{};  ///< the loaded, validated system
  /// Kernel quantity feeding each input, inputs[0 .. system.input_count).
  std::array<Quantity, fuzzy::kMaxInputs> input_quantity{};
  std::uint8_t stability_output = 0;  ///< index of the output published as the stability
  /// Stability class of each term of the stability output, terms[0 .. term_count).
  std::array<StabilityClass, fuzzy::kMaxTermsPerVariable> term_class{};
  /// Changes on every (re)load; lets a Workspace notice that its rules were replaced even when a
  /// slot is reused at the same address.
  std::uint32_t generation = 0;
};

/// Why bind_rules() refused.
enum class BindError : std::uint8_t {
  kNone,
  kUnknownInput,         ///< a binding names an input the system does not have
  kUnboundInput,         ///< a system input has no binding
  kDuplicateBinding,     ///< two bindings name the same input
  kUnknownOutput,        ///< the stability output is not an output of the system
  kNoStabilityClasses,   ///< its terms are neither less/moderate/high by name nor exactly three
                         ///< at distinct centroids
  kClassOrderDisagrees,  ///< named classes do not rise with the terms' centroids
  kNoRules,              ///< the system has no rules (check warns; the cycle refuses)
  kDefaultOutsideRange,  ///< an output's DEFAULT value lies outside its range
};

/// What bind_rules() found wrong, for the message.
struct BindReport {
  BindError error = BindError::kNone;  ///< kNone on success
  std::uint8_t binding = 0;  ///< kUnknownInput / kDuplicateBinding: index into the bindings
  std::uint8_t input = 0;    ///< kUnboundInput: index of the system input
  std::uint8_t output = 0;   ///< kDefaultOutsideRange: index of the output
};

/// Resolve `bindings` and `stability_output` against `rules.system` and fill the rest of
/// `rules` (input_quantity, stability_output, term_class). Terms map to classes by name
/// (less|low -> less, moderate|medium -> moderate, high -> high, case-insensitive), which must
/// rise with the terms' centroids, otherwise, when the output has exactly three terms, by
/// centroid (lowest: less), never by declaration order. Refuses a system without rules and a
/// DEFAULT outside its output's range, which `stiffis check` only warns about.
/// `rules.generation` is untouched.
[[nodiscard]] bool bind_rules(std::span<const Binding> bindings, std::string_view stability_output,
                              RuleSet& rules, BindReport& report);

}  // namespace stiffis::cycle
