#pragma once
// Evaluation of a loaded System: the per-cycle entry point of the fuzzy engine.
//
//   fuzzy::Workspace ws;                 // once, per thread / per engine instance
//   fuzzy::reset(system, ws);            // mandatory: compiles the plan for this System
//   ...every cycle:
//   auto status = fuzzy::evaluate(system, ws, inputs, outputs);
//   ws.report().rule_strength[r] ...     // which rules fired, read-only
//
// Units: inputs and outputs in their variables' units (the System's ranges); memberships,
// strengths and activations are dimensionless in [0, 1].
// Memory: everything lives in the caller-owned Workspace (fixed size, set by capacity.h); no
// heap, no exceptions, no OS calls, no static state.
// Thread-safety: the System is read-only and may be shared; a Workspace is used by one thread at
// a time. Distinct Workspaces are independent.

#include <stiffis/fuzzy/detail/plan.h>
#include <stiffis/fuzzy/system.h>

#include <array>
#include <cstdint>
#include <span>

namespace stiffis::fuzzy {

/// Bits of EvalReport::input_flags[i], set per evaluation.
enum InputFlag : std::uint8_t {
  kInputClamped = 1u << 0,    ///< outside its range; clamped to the nearer end (as evalfis)
  kInputNotFinite = 1u << 1,  ///< NaN or infinite; the evaluation was refused
};

/// Bits of EvalReport::output_flags[o], set per evaluation.
enum OutputFlag : std::uint8_t {
  kOutputNoRuleFired = 1u << 0,   ///< no rule reached the output: the DefaultPolicy value
  kOutputInputClamped = 1u << 1,  ///< computed from at least one clamped input
  /// A rule fired, but the aggregated set has zero area (at the samples, for sampled methods:
  /// e.g. a term narrower than the sample step): the DefaultPolicy value was returned. Its own
  /// flag because the cause is the output's terms, not the inputs.
  kOutputZeroArea = 1u << 2,
};

/// Result of one evaluate() call.
enum class EvalStatus : std::uint8_t {
  kOk,              ///< outputs written (flags may still say clamped / no rule fired)
  kInputNotFinite,  ///< an input was NaN/inf: outputs untouched, that input flagged
  kArityMismatch,   ///< inputs.size() != input_count or outputs.size() < output_count
  /// The Workspace was not reset() for this System (never, or last for another one): nothing
  /// read or written, outputs and report untouched.
  kNotReset,
};

/// What the last evaluate() found: which rules fired and how strongly. Written by every
/// evaluate() that returns kOk (input_flags also on kInputNotFinite), zeroed by reset(); entries
/// past the System's counts stay 0. Read-only for the caller.
struct EvalReport {
  /// Per rule, in file order: antecedent x weight, in [0, 1]; 0 = the rule did not fire.
  std::array<Scalar, kMaxRules> rule_strength{};
  /// Per input term: membership of the (clamped) input.
  std::array<std::array<Scalar, kMaxTermsPerVariable>, kMaxInputs> input_membership{};
  /// Per output term: the greatest strength of the rules concluding it (0: none fired). The
  /// clip level (or scale) of that term when its output aggregates with max.
  std::array<std::array<Scalar, kMaxTermsPerVariable>, kMaxOutputs> term_activation{};
  std::array<std::uint8_t, kMaxInputs> input_flags{};    ///< InputFlag bits per input
  std::array<std::uint8_t, kMaxOutputs> output_flags{};  ///< OutputFlag bits per output
};

/// Per-instance working memory (the "Data" of the Model/Data split): the plan reset() compiles,
/// the report of the last evaluation and the engine's scratch. Default-constructed it is bound
/// to no System: evaluate() refuses it with kNotReset. Copyable (a copy keeps the binding).
class Workspace {
 public:
  /// The introspection view of the last evaluation. O(1); valid until the next reset/evaluate.
  [[nodiscard]] const EvalReport& report() const { return report_; }

 private:
  friend struct detail::WorkspaceAccess;
  EvalReport report_{};
  detail::Plan plan_{};
  detail::Scratch scratch_{};
};

/// Compile the plan of `system` (a validated one) into `ws` and bind `ws` to it: zeroes the
/// report; last output of each output = its default (the range midpoint when none, and for
/// DefaultPolicy::kKeepLast); picks per output one centroid/defuzzifier strategy and for the
/// rules one firing strategy; samples the output terms into the Workspace where they fit and
/// writes there the exact-centroid table of each exact output of clipped, max-aggregated
/// piecewise-linear terms. Call once after loading, after a hot reload and after any change to
/// the System (the binding is by address: a System changed in place is not detected).
/// Cost: O(terms x samples) membership evaluations per sampled output, O(2^terms x vertices)
/// per table, O(rules x tokens); off the cycle. No heap, no failure.
void reset(const System& system, Workspace& ws);

/// True when `ws` was last reset() for `system` (the same object), i.e. evaluate() will run.
/// O(1).
[[nodiscard]] bool is_reset_for(const Workspace& ws, const System& system);

/// Evaluate all outputs for `inputs` (in the System's input order, one per input). Writes
/// outputs[0 .. output_count). MATLAB evalfis semantics: inputs outside a range are clamped
/// (kInputClamped); NaN/inf inputs are refused before any arithmetic; an output whose
/// aggregated set is empty reads its DefaultPolicy value, flagged kOutputNoRuleFired when no
/// rule fired, kOutputZeroArea when one did but no sample (or, exact, no interval) is above 0.
/// Rule strength = weight x antecedent.
/// Errors, checked in this order, each leaving outputs untouched: kNotReset, kArityMismatch,
/// kInputNotFinite (see EvalStatus).
/// Cost: fuzzify every input term once, fire every rule once, then per output the strategy
/// reset() chose: cached sampled centroid O(active terms x samples in their supports) vector
/// operations; closed-form centroid (sampled or exact, linear terms) O(vertices x active terms),
/// independent of the sample count; exact-centroid table O(table pieces), no division; general
/// paths O(contributions x samples), or for the exact centroid of curved terms a bounded
/// Gauss-Kronrod quadrature. No loop depends on input values beyond these bounds. Stack: a few
/// KiB (the aggregated set of the general paths).
[[nodiscard]] EvalStatus evaluate(const System& system, Workspace& ws,
                                  std::span<const Scalar> inputs, std::span<Scalar> outputs);

}  // namespace stiffis::fuzzy
