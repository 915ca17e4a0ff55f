#pragma once
// NOT part of the contract: the storage of the evaluation plan that fuzzy::reset() compiles into
// a Workspace. It is in an installed header only because a Workspace holds it by value (no heap);
// its layout changes without notice. Nothing outside lib/fuzzy/src may read or write it: the
// introspection view is fuzzy::EvalReport (engine.h).

#include <stiffis/fuzzy/system.h>

#include <array>
#include <cstdint>

namespace stiffis::fuzzy::detail {

/// How one rule's antecedent is computed. The folded forms are `t1 t2 OP t3 OP ...` of unhedged
/// terms with one connective throughout, evaluated over Plan::rule_operands without a stack
/// (same order, same result as the RPN).
enum class RuleForm : std::uint8_t {
  kRpn,              ///< the general RPN over the rule's tokens
  kAndMin,           ///< AND chain, min
  kAndProduct,       ///< AND chain, product
  kOrMax,            ///< OR chain, max
  kOrProbabilistic,  ///< OR chain, a + b - ab
  kOrBoundedSum,     ///< OR chain, min(1, a + b)
};

/// How the rules fire, one choice for the whole System.
enum class FiringStrategy : std::uint8_t {
  kPerRule,  ///< each rule by its own RuleForm
  kAndMin,   ///< every rule kAndMin: one branch-free loop
  /// Every rule kAndMin of at most three operands with one consequent (the shipped shape): the
  /// activation is written through Plan::rule_slot, no inner loop.
  kAndMinOneConsequent,
};

/// How one output is computed from the rule strengths and term activations.
enum class OutputStrategy : std::uint8_t {
  kWeightedAverage,  ///< sum(w_r z_r) / sum(w_r) over the singleton conclusions
  kExactTable,       ///< exact centroid from the reset() table (clipped linear terms)
  kExactGeneral,     ///< exact centroid of the aggregated set: breakpoints, closed form or GK
  kCentroidCached,   ///< sampled centroid, vector loop over the cached term rows
  kCentroidLinear,   ///< sampled centroid, closed-form piece walk (linear terms, uncached or big N)
  kSampledCached,    ///< bisector / maxima over the cached term rows
  kSampledGeneral,   ///< any sampled method over the aggregated set evaluated pointwise
};

/// The compiled plan: a function of the System only, written by reset(), read by evaluate().
struct Plan {
  const System* system = nullptr;  ///< the System it was compiled for (nullptr: none)
  FiringStrategy firing = FiringStrategy::kPerRule;
  /// Antecedent operands the folded rules use (<= kMaxAntecedentsPerRule).
  std::uint8_t operand_count = kMaxAntecedentsPerRule;
  std::array<OutputStrategy, kMaxOutputs> output_strategy{};
  /// 1 when every rule concluding output o uses max aggregation, one implication, and no hedge
  /// or NOT in the conclusion: one clip (or scale) per term by the strongest rule is exact.
  std::array<std::uint8_t, kMaxOutputs> clip_per_term{};
  std::array<Implication, kMaxOutputs> implication{};      ///< that one implication
  std::array<std::uint32_t, kMaxOutputs> output_inputs{};  ///< bit i: input i feeds output o
  /// Term samples m_t(x_i) of outputs whose grid fits: term_count rows of stride
  /// round_up(N, kSampleBlock) each, zero beyond N; or an exact-centroid table.
  std::array<Scalar, kSampleCacheScalars> term_samples{};
  std::array<std::uint16_t, kMaxOutputs> samples_offset{};  ///< first Scalar of output o's data
  /// Subsets of terms in output o's exact-centroid table (0: no table).
  std::array<std::uint16_t, kMaxOutputs> exact_groups{};
  std::array<std::uint32_t, kMaxOutputs> samples_count{};  ///< N cached for output o (0: none)
  /// Per cached output term: blocks [begin, end) of kSampleBlock samples where its row is > 0.
  std::array<std::array<std::uint16_t, kMaxTermsPerVariable>, kMaxOutputs> support_begin{};
  std::array<std::array<std::uint16_t, kMaxTermsPerVariable>, kMaxOutputs> support_end{};
  std::array<RuleForm, kMaxRules> rule_form{};      ///< per rule
  std::array<std::uint8_t, kMaxRules> rule_slot{};  ///< kAndMinOneConsequent: output << 4 | term
  /// Folded rules' operands as indices into Scratch::fuzzified, padded with the identity.
  std::array<std::array<std::uint8_t, kMaxAntecedentsPerRule>, kMaxRules> rule_operands{};
};

/// Per-evaluation working memory that is neither plan nor report.
struct Scratch {
  /// Memberships flat, [input * kMaxTermsPerVariable + term], then 1 and 0 (AND / OR identity).
  std::array<Scalar, kMaxInputs * kMaxTermsPerVariable + 2> fuzzified{};
  std::array<Scalar, kMaxOutputs> last_output{};  ///< previous crisp outputs (DEFAULT := NC)
};

struct WorkspaceAccess;  // lib/fuzzy/src/workspace_access.h: the engine's (and tests') key

}  // namespace stiffis::fuzzy::detail
