#pragma once
// Evaluation of a loaded System: the per-cycle entry point of the fuzzy engine.
//
//   fuzzy::Workspace ws;                 // once, per thread / per engine instance
//   fuzzy::reset(system, ws);
//   ...every cycle:
//   auto status = fuzzy::evaluate(system, ws, inputs, outputs);
//
// Cost: bounded by the capacities (no loop depends on input values), no heap, no exceptions, no
// OS calls. Re-entrant: the System is read-only; each thread uses its own Workspace.

#include <array>
#include <cstdint>
#include <span>

#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {

/// Bits of Workspace::input_flags[i], set per evaluation.
enum InputFlag : std::uint8_t {
  kInputClamped = 1u << 0,    ///< outside its range; clamped to the nearer end (as evalfis)
  kInputNotFinite = 1u << 1,  ///< NaN or infinite; the evaluation was refused
};

/// Bits of Workspace::output_flags[o], set per evaluation.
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
};

/// Per-instance working memory (the "Data" of the Model/Data split). Public fields are the
/// introspection view of the last evaluation; scratch fields are the engine's own.
struct Workspace {
  std::array<Scalar, kMaxRules> rule_strength{};         ///< per rule: antecedent x weight
  std::array<std::uint8_t, kMaxInputs> input_flags{};    ///< InputFlag bits per input
  std::array<std::uint8_t, kMaxOutputs> output_flags{};  ///< OutputFlag bits per output
  std::array<Scalar, kMaxOutputs> last_output{};         ///< previous crisp outputs (for NC)

  // Scratch: memberships of every input term, activation of every output term.
  std::array<std::array<Scalar, kMaxTermsPerVariable>, kMaxInputs> input_membership{};
  std::array<std::array<Scalar, kMaxTermsPerVariable>, kMaxOutputs> term_activation{};

  // Prepared by reset(), read by evaluate(); stale if the System changes without a reset().
  const System* prepared = nullptr;  ///< the System the fields below were computed for
  /// Term samples m_t(x_i) of outputs whose grid fits: term_count rows of stride
  /// round_up(N, kSampleBlock) each, zero beyond N.
  std::array<Scalar, kSampleCacheScalars> term_samples{};
  /// First Scalar of output o's rows, or of its exact-centroid table (linear_envelope.h).
  std::array<std::uint16_t, kMaxOutputs> samples_offset{};
  /// Subsets of terms in output o's exact-centroid table in term_samples (0: no table).
  std::array<std::uint16_t, kMaxOutputs> exact_groups{};
  std::array<std::uint32_t, kMaxOutputs> samples_count{};  ///< N cached for output o (0: none)
  std::array<SampleWeighting, kMaxOutputs> samples_weighting{};  ///< grid cached for output o
  std::array<std::uint32_t, kMaxOutputs> output_inputs{};        ///< bit i: input i feeds output o
  /// Per rule: 0 = general RPN; else `t1 t2 OP t3 OP ...` of unhedged terms, one OP throughout,
  /// folded over rule_operands without a stack (same order, same result): 1 AND min, 2 AND
  /// product, 3 OR max, 4 OR probabilistic, 5 OR bounded sum.
  std::array<std::uint8_t, kMaxRules> rule_form{};
  std::uint8_t rules_form = 0;  ///< the rule_form shared by every rule, 0 when they differ
  /// 1 when every rule has exactly one consequent: rule_slot then names its term_activation
  /// entry (output << 4 | term), so the firing loop needs no inner loop.
  std::uint8_t rules_single_consequent = 0;
  std::array<std::uint8_t, kMaxRules> rule_slot{};  ///< see rules_single_consequent
  /// Antecedent operands the folded rules actually use (<= kMaxAntecedentsPerRule).
  std::uint8_t rules_operand_count = kMaxAntecedentsPerRule;
  /// Folded rules' operands as indices into `fuzzified`, padded with the operator's identity.
  std::array<std::array<std::uint8_t, kMaxAntecedentsPerRule>, kMaxRules> rule_operands{};
  /// Memberships flat, [input * kMaxTermsPerVariable + term], then 1 and 0 (AND / OR identity).
  std::array<Scalar, kMaxInputs * kMaxTermsPerVariable + 2> fuzzified{};
  /// Per output: 1 when every rule concluding it uses max aggregation, one implication, and no
  /// hedge or NOT in the conclusion, so one clip (or scale) per term by the strongest rule is
  /// exact.
  std::array<std::uint8_t, kMaxOutputs> output_clip_per_term{};
  std::array<Implication, kMaxOutputs> output_implication{};  ///< that one implication
  /// Per cached output term: blocks [begin, end) of kSampleBlock samples where its row is > 0.
  std::array<std::array<std::uint16_t, kMaxTermsPerVariable>, kMaxOutputs> support_begin{};
  std::array<std::array<std::uint16_t, kMaxTermsPerVariable>, kMaxOutputs>
      support_end{};  ///< see above
};

/// Prepare `ws` for `system` (a validated one): clears flags; last_output = each output's default
/// (the range midpoint when none, and for DefaultPolicy::kKeepLast); samples the output terms
/// into the cache where they fit, and writes there the exact-centroid table of each exact output
/// of clipped, max-aggregated piecewise-linear terms. Call once after loading, after a hot
/// reload and after any change to the System. Cost: O(terms x samples) membership evaluations,
/// O(2^terms x vertices) for a table; no heap.
void reset(const System& system, Workspace& ws);

/// Evaluate all outputs for `inputs` (in the System's input order, one per input). Writes
/// outputs[0 .. output_count). See EvalStatus for failure semantics. MATLAB evalfis semantics:
/// inputs outside a range are clamped (kInputClamped); NaN/inf inputs are refused before any
/// arithmetic; an output whose aggregated set is empty reads its DefaultPolicy value, flagged
/// kOutputNoRuleFired when no rule fired, kOutputZeroArea when one did but no sample (or, exact,
/// no interval) is above 0. Rule strength = weight x antecedent.
/// Cost: fuzzify every input term once, fire every rule once, then per output either the
/// exact centroid from the reset() table (clipped terms: one pass over its pieces, about 40
/// instructions each, no division), the closed-form piece walk (max aggregation of clipped or
/// scaled piecewise-linear terms: exact centroid without a table, sampled centroid when
/// N >= 256 or the samples are not cached; O(vertices x active terms), independent of N, same
/// sums as sample by sample up to rounding) or O(active terms x samples) vector operations over
/// the reset() cache. Shipped system at -O3, g++ 12, x86-64: about 2,950 instructions (101
/// points), 2,080 (exact). Other shapes: bounded Gauss-Kronrod for curved terms in the exact
/// centroid. Stack: about 8 KiB at most.
[[nodiscard]] EvalStatus evaluate(const System& system, Workspace& ws,
                                  std::span<const Scalar> inputs, std::span<Scalar> outputs);

}  // namespace stiffis::fuzzy
