// reset(): compile a System into the read-only plan evaluate() follows. Every decision that
// depends only on the System is taken here, once: how each rule's antecedent is computed, how
// the rules fire, and for each output one strategy (and its cached samples or exact table).

#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>

#include "conclusions.h"
#include "linear_envelope.h"
#include "output_grid.h"
#include "workspace_access.h"

namespace stiffis::fuzzy {
namespace {

using detail::OutputStrategy;
using detail::Plan;
using detail::RuleForm;

// From this many cached samples the closed-form sampled centroid (its cost independent of N)
// is cheaper than the vector loop over the cache (its cost proportional to N); callgrind on
// the shipped system put the crossing near here.
constexpr std::uint32_t kClosedFormMinSamples = 256;

bool is_sampled(Defuzzifier d) {
  return d != Defuzzifier::kCentroidExact && d != Defuzzifier::kWeightedAverage;
}

// The folded form of a rule, or kRpn when it has none.
RuleForm rule_form_of(const Rule& rule, const RuleBlock& block) {
  if (rule.token_count == 0 || rule.token_count % 2 == 0) return RuleForm::kRpn;
  if ((std::size_t{rule.token_count} + 1) / 2 > kMaxAntecedentsPerRule) return RuleForm::kRpn;
  TokenKind op = TokenKind::kAnd;
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const RuleToken& tok = rule.tokens[k];
    const bool want_term = k == 0 || k % 2 == 1;
    if (want_term) {
      if (tok.kind != TokenKind::kTerm || tok.hedge != Hedge::kNone) return RuleForm::kRpn;
    } else {
      if (tok.kind != TokenKind::kAnd && tok.kind != TokenKind::kOr) return RuleForm::kRpn;
      if (k == 2) op = tok.kind;
      if (tok.kind != op) return RuleForm::kRpn;
    }
  }
  if (op == TokenKind::kAnd) {
    // Padding with 1 is exact for min and product, not for the bounded difference.
    if (block.and_operator == AndOperator::kMin) return RuleForm::kAndMin;
    if (block.and_operator == AndOperator::kProduct) return RuleForm::kAndProduct;
    return RuleForm::kRpn;
  }
  switch (block.or_operator) {
    case OrOperator::kMax:
      return RuleForm::kOrMax;
    case OrOperator::kProbabilisticOr:
      return RuleForm::kOrProbabilistic;
    case OrOperator::kBoundedSum:
      return RuleForm::kOrBoundedSum;
  }
  return RuleForm::kRpn;
}

bool pads_with_one(RuleForm form) {
  return form == RuleForm::kAndMin || form == RuleForm::kAndProduct;
}

// Whether one clip (or scale) per term by its strongest rule is exact for output o (see
// Plan::clip_per_term), and the one implication its rules share.
bool clip_per_term(const System& system, std::size_t o, Implication& implication) {
  bool first = true;
  return detail::for_each_conclusion(
      system, o, [&](std::size_t, const RuleBlock& block, const Consequent& con) {
        if (first) {
          implication = block.implication;
          first = false;
        }
        return block.aggregation == Aggregation::kMax && block.implication == implication &&
               !con.negated && con.hedge == Hedge::kNone;
      });
}

bool all_terms_linear(const OutputVariable& out) {
  for (std::size_t t = 0; t < out.term_count; ++t) {
    if (!is_piecewise_linear(out.terms[t].mf.kind)) return false;
  }
  return true;
}

// Cache output o's term rows at plan.term_samples[used ..): row t holds m_t(x_i), i < N, then
// zeros up to the padded stride; and the blocks where each row is above 0. Returns the Scalars
// used, 0 when they do not fit.
std::size_t cache_samples(const System& system, std::size_t o, Plan& plan, std::size_t used) {
  const OutputVariable& out = system.outputs[o];
  const detail::Grid g = detail::grid_of(out);
  const std::size_t stride = detail::padded(g.n);
  const std::size_t need = stride * out.term_count;
  if (used + need > kSampleCacheScalars) return 0;
  Scalar* rows = plan.term_samples.data() + used;
  for (std::size_t t = 0; t < out.term_count; ++t) {
    std::size_t begin = stride, end = 0;
    for (std::size_t i = 0; i < stride; ++i) {
      const Scalar m = i < g.n ? membership(system, out.terms[t].mf, g.x(i)) : Scalar(0);
      rows[t * stride + i] = m;
      if (m > 0) {
        begin = i < begin ? i : begin;
        end = i + 1;
      }
    }
    plan.support_begin[o][t] = static_cast<std::uint16_t>(begin / kSampleBlock);
    plan.support_end[o][t] =
        static_cast<std::uint16_t>(begin < end ? (end + kSampleBlock - 1) / kSampleBlock : 0);
  }
  plan.samples_offset[o] = static_cast<std::uint16_t>(used);
  plan.samples_count[o] = out.sample_count;
  return need;
}

// Output o's strategy, with what it needs written into the plan from term_samples[used ..).
// Returns the Scalars of term_samples it took.
std::size_t compile_output(const System& system, std::size_t o, Plan& plan, std::size_t used) {
  const OutputVariable& out = system.outputs[o];
  const bool per_term = plan.clip_per_term[o] != 0;
  if (out.defuzzifier == Defuzzifier::kWeightedAverage) {
    plan.output_strategy[o] = OutputStrategy::kWeightedAverage;
    return 0;
  }
  if (out.defuzzifier == Defuzzifier::kCentroidExact) {
    plan.output_strategy[o] = OutputStrategy::kExactGeneral;
    if (!per_term || plan.implication[o] != Implication::kMin) return 0;
    std::size_t groups = 0;
    const std::size_t need = detail::prepare_exact_table(
        system, out, plan.term_samples.data() + used, kSampleCacheScalars - used, groups);
    if (need == 0) return 0;
    plan.output_strategy[o] = OutputStrategy::kExactTable;
    plan.samples_offset[o] = static_cast<std::uint16_t>(used);
    plan.exact_groups[o] = static_cast<std::uint16_t>(groups);
    return need;
  }
  plan.output_strategy[o] = OutputStrategy::kSampledGeneral;
  if (!per_term || !is_sampled(out.defuzzifier) || out.sample_count < 2) return 0;
  const std::size_t need = cache_samples(system, o, plan, used);
  const bool cached = need != 0;
  if (out.defuzzifier == Defuzzifier::kCentroid) {
    const bool linear = all_terms_linear(out);
    if (cached && (out.sample_count < kClosedFormMinSamples || !linear)) {
      plan.output_strategy[o] = OutputStrategy::kCentroidCached;
    } else if (linear) {
      plan.output_strategy[o] = OutputStrategy::kCentroidLinear;
    }
  } else if (cached) {
    plan.output_strategy[o] = OutputStrategy::kSampledCached;
  }
  return need;
}

// The per-rule forms, the firing strategy and which inputs feed which output.
void compile_rules(const System& system, Plan& plan, bool fast) {
  std::size_t operands = 1;
  bool all_and_min = system.rule_count > 0, one_consequent = true;
  for (std::size_t r = 0; r < system.rule_count && r < kMaxRules; ++r) {
    const Rule& rule = system.rules[r];
    const RuleForm form = fast && rule.block < system.block_count
                              ? rule_form_of(rule, system.blocks[rule.block])
                              : RuleForm::kRpn;
    plan.rule_form[r] = form;
    all_and_min = all_and_min && form == RuleForm::kAndMin;
    plan.rule_operands[r].fill(
        static_cast<std::uint8_t>(pads_with_one(form) ? detail::kOneSlot : detail::kZeroSlot));
    for (std::size_t k = 0; form != RuleForm::kRpn && k < rule.token_count; k += (k == 0 ? 1 : 2)) {
      plan.rule_operands[r][k == 0 ? 0 : (k + 1) / 2] = static_cast<std::uint8_t>(
          rule.tokens[k].variable * kMaxTermsPerVariable + rule.tokens[k].term);
    }
    std::uint32_t inputs = 0;
    for (std::size_t k = 0; k < rule.token_count && k < kMaxRuleTokens; ++k) {
      if (rule.tokens[k].kind == TokenKind::kTerm && rule.tokens[k].variable < 32) {
        inputs |= std::uint32_t{1} << rule.tokens[k].variable;
      }
    }
    for (std::size_t c = 0; c < rule.consequent_count && c < kMaxOutputs; ++c) {
      if (rule.consequents[c].variable < kMaxOutputs) {
        plan.output_inputs[rule.consequents[c].variable] |= inputs;
      }
    }
    const std::size_t terms = (std::size_t{rule.token_count} + 1) / 2;
    operands = terms > operands ? terms : operands;
    if (rule.consequent_count != 1) {
      one_consequent = false;
      continue;
    }
    plan.rule_slot[r] =
        static_cast<std::uint8_t>(rule.consequents[0].variable << 4 | rule.consequents[0].term);
  }
  plan.operand_count = static_cast<std::uint8_t>(
      operands < kMaxAntecedentsPerRule ? operands : kMaxAntecedentsPerRule);
  static_assert(kMaxOutputs <= 16 && kMaxTermsPerVariable <= 16, "rule_slot packs two nibbles");
  if (!all_and_min) {
    plan.firing = detail::FiringStrategy::kPerRule;
  } else if (one_consequent && plan.operand_count <= 3) {
    plan.firing = detail::FiringStrategy::kAndMinOneConsequent;
  } else {
    plan.firing = detail::FiringStrategy::kAndMin;
  }
}

void compile(const System& system, Workspace& ws, bool fast) {
  using Access = detail::WorkspaceAccess;
  Access::report(ws) = EvalReport{};
  detail::Scratch& scratch = Access::scratch(ws);
  scratch.fuzzified.fill(0);
  scratch.fuzzified[detail::kOneSlot] = 1;
  Plan& plan = Access::plan(ws);
  // Field by field rather than `plan = Plan{}`: term_samples is rewritten where it is used.
  plan.samples_count.fill(0);
  plan.samples_offset.fill(0);
  plan.exact_groups.fill(0);
  plan.output_inputs.fill(0);
  plan.rule_form.fill(RuleForm::kRpn);
  plan.clip_per_term.fill(0);
  plan.output_strategy.fill(OutputStrategy::kSampledGeneral);
  std::size_t used = 0;
  for (std::size_t o = 0; o < system.output_count && o < kMaxOutputs; ++o) {
    scratch.last_output[o] = detail::default_of(system.outputs[o]);
    Implication implication = Implication::kMin;
    plan.clip_per_term[o] = clip_per_term(system, o, implication) ? 1 : 0;
    plan.implication[o] = implication;
    if (fast) {
      used += compile_output(system, o, plan, used);
    } else {
      const Defuzzifier d = system.outputs[o].defuzzifier;
      plan.output_strategy[o] =
          d == Defuzzifier::kWeightedAverage ? OutputStrategy::kWeightedAverage
          : d == Defuzzifier::kCentroidExact ? OutputStrategy::kExactGeneral
                                             : OutputStrategy::kSampledGeneral;
    }
  }
  compile_rules(system, plan, fast);
  plan.system = &system;
}

}  // namespace

void reset(const System& system, Workspace& ws) {
  compile(system, ws, true);
}

bool is_reset_for(const Workspace& ws, const System& system) {
  return detail::WorkspaceAccess::plan(ws).system == &system;
}

namespace detail {
void reset_reference(const System& system, Workspace& ws) {
  compile(system, ws, false);
}
}  // namespace detail

}  // namespace stiffis::fuzzy
