// evaluate(): fuzzify each input once, fire every rule once, then per output run the one
// strategy reset() compiled into the plan (plan.cpp). The sampled strategies run in fixed
// blocks of kSampleBlock samples over term samples cached by reset(), so the inner loops have
// constant trip counts and vectorise.

#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>

#include <cmath>
#include <cstring>

#include "aggregate.h"
#include "conclusions.h"
#include "linear_envelope.h"
#include "output_grid.h"
#include "workspace_access.h"

namespace stiffis::fuzzy {
namespace {

using detail::Grid;
using detail::grid_of;
using detail::OutputStrategy;
using detail::padded;
using detail::Plan;
using detail::RuleForm;

constexpr std::size_t kBlock = kSampleBlock;

// Antecedent of one rule, in RPN over the fuzzified inputs.
Scalar fire(const Rule& rule, const RuleBlock& block, const EvalReport& report) {
  std::array<Scalar, kMaxRuleTokens> stack;
  std::size_t top = 0;
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const RuleToken& tok = rule.tokens[k];
    switch (tok.kind) {
      case TokenKind::kTerm:
        stack[top++] = apply_hedge(tok.hedge, report.input_membership[tok.variable][tok.term]);
        break;
      case TokenKind::kAnd:
        --top;
        stack[top - 1] = apply_and(block.and_operator, stack[top - 1], stack[top]);
        break;
      case TokenKind::kOr:
        --top;
        stack[top - 1] = apply_or(block.or_operator, stack[top - 1], stack[top]);
        break;
      case TokenKind::kNot:
        stack[top - 1] = Scalar(1) - stack[top - 1];
        break;
    }
  }
  return stack[0];
}

// Everything the sampled defuzzifiers need to produce mu_i block by block.
struct SampledSet {
  const detail::AggregatedSet* set = nullptr;
  Grid grid;
  // Fast path: max aggregation, one implication, plain consequents, samples cached.
  bool cached_fast = false;
  Implication implication = Implication::kMin;
  const Scalar* rows = nullptr;  // term_count rows of `stride`
  std::size_t stride = 0;
  const Scalar* activation = nullptr;  // per term
  std::size_t term_count = 0;

  // mu of samples [first, first + kBlock); zero beyond n.
  void block(std::size_t first, Scalar* __restrict mu) const {
    if (cached_fast) {
      for (std::size_t j = 0; j < kBlock; ++j) mu[j] = 0;
      for (std::size_t t = 0; t < term_count; ++t) {
        const Scalar a = activation[t];
        const Scalar* __restrict row = rows + t * stride + first;
        if (implication == Implication::kMin) {
          for (std::size_t j = 0; j < kBlock; ++j) mu[j] = max_of(mu[j], min_of(a, row[j]));
        } else {
          for (std::size_t j = 0; j < kBlock; ++j) mu[j] = max_of(mu[j], a * row[j]);
        }
      }
      return;
    }
    for (std::size_t j = 0; j < kBlock; ++j) {
      mu[j] = first + j < grid.n ? set->at(grid.x(first + j)) : Scalar(0);
    }
  }
  [[nodiscard]] Scalar sample(std::size_t i) const {
    if (cached_fast) {
      Scalar m = 0;
      for (std::size_t t = 0; t < term_count; ++t) {
        m = max_of(m, apply_implication(implication, activation[t], rows[t * stride + i]));
      }
      return m;
    }
    return set->at(grid.x(i));
  }
};

struct Defuzzified {
  Scalar value = 0;
  bool empty = true;  // aggregated set has no mass / no maximum above 0
};

// Centroid: sum(w_i x_i mu_i) / sum(w_i mu_i), w = 1 (MATLAB, fuzzylite) or trapezoid weights.
Defuzzified centroid(const SampledSet& s, SampleWeighting weighting) {
  const Grid& g = s.grid;
  std::array<Scalar, kBlock> lane_area{}, lane_moment{}, mu{}, offsets{};
  for (std::size_t j = 0; j < kBlock; ++j) offsets[j] = static_cast<Scalar>(j) + g.offset;
  Scalar first_mu = 0, last_mu = 0;
  for (std::size_t first = 0; first < g.n; first += kBlock) {
    s.block(first, mu.data());
    const Scalar base = static_cast<Scalar>(first);
    for (std::size_t j = 0; j < kBlock; ++j) {
      const Scalar x = g.lo + (base + offsets[j]) * g.step;
      lane_area[j] += mu[j];
      lane_moment[j] += x * mu[j];
    }
    if (first == 0) first_mu = mu[0];
    if (g.n - 1 - first < kBlock) last_mu = mu[g.n - 1 - first];
  }
  Scalar area = 0, moment = 0;
  for (std::size_t j = 0; j < kBlock; ++j) {
    area += lane_area[j];
    moment += lane_moment[j];
  }
  if (weighting == SampleWeighting::kTrapezoid) {
    // Trapezoid rule on a uniform grid: the end points weigh one half (the step cancels).
    area -= Scalar(0.5) * (first_mu + last_mu);
    moment -= Scalar(0.5) * (g.x(0) * first_mu + g.x(g.n - 1) * last_mu);
  }
  if (!(area > 0)) return {};
  return {moment / area, false};
}

#if defined(STIFFIS_FUZZY_SCALAR_LANES)
// One lane of plain Scalar: for targets without SIMD (a Cortex-M4F), where GCC lowers a 16-byte
// vector extension element by element through memory and the vectors only cost instructions.
// The sums run in a different order than with four lanes (float rounding, not the method).
constexpr std::size_t kLanes = 1;
using Vec = Scalar;
Vec load(const Scalar* p) {
  return *p;
}
Vec splat(Scalar a) {
  return a;
}
Scalar hsum(Vec v) {
  return v;
}
#else
// 16-byte vectors of Scalar (GCC/Clang vector extension): the baseline SIMD width of x86-64
// (SSE2) and AArch64 (NEON), plain scalar code elsewhere. 2 doubles or 4 floats.
constexpr std::size_t kLanes = 16 / sizeof(Scalar);
using Vec = Scalar __attribute__((vector_size(kLanes * sizeof(Scalar))));
Vec load(const Scalar* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
Vec splat(Scalar a) {
  return Vec{} + a;
}
Scalar hsum(Vec v) {
  Scalar s = 0;
  for (std::size_t k = 0; k < kLanes; ++k) s += v[k];
  return s;
}
#endif
constexpr Vec kZeroVec{};
Vec vmax(Vec a, Vec b) {
  return a < b ? b : a;
}
Vec vmin(Vec a, Vec b) {
  return b < a ? b : a;
}
static_assert(kBlock % kLanes == 0);
constexpr std::size_t kVecPerBlock = kBlock / kLanes;

// The default configuration's hot path: centroid of max-aggregated, per-term clipped (or
// scaled) cached rows, skipping blocks outside every active term's support. Sums mu_i and
// i mu_i; sum x_i mu_i / sum mu_i = lo + step (sum i mu_i / sum mu_i + offset).
Defuzzified centroid_cached(const SampledSet& s, const Plan& plan, std::size_t o,
                            SampleWeighting weighting) {
  const Grid& g = s.grid;
  // Only the blocks in the union of the active terms' supports can hold mass.
  std::size_t lo_block = ~std::size_t{0}, hi_block = 0;
  for (std::size_t t = 0; t < s.term_count; ++t) {
    if (!(s.activation[t] > 0) || plan.support_begin[o][t] >= plan.support_end[o][t]) continue;
    lo_block = plan.support_begin[o][t] < lo_block ? plan.support_begin[o][t] : lo_block;
    hi_block = plan.support_end[o][t] > hi_block ? plan.support_end[o][t] : hi_block;
  }
  if (lo_block >= hi_block) return {};
  // Block by block, the block's mu in registers: each active term whose support touches the
  // block folds in with one min (or product) and one max per vector, then the block's sums.
  // sum i mu_i = sum over blocks of (base sum mu_j + sum j mu_j), j the index in the block.
  const bool clip = s.implication == Implication::kMin;
  std::array<Vec, kVecPerBlock> in_block{};
  for (std::size_t v = 0; v < kVecPerBlock; ++v) {
    std::array<Scalar, kLanes> lanes{};
    for (std::size_t k = 0; k < kLanes; ++k) lanes[k] = static_cast<Scalar>(v * kLanes + k);
    std::memcpy(&in_block[v], lanes.data(), sizeof(Vec));
  }
  Vec area_sum = kZeroVec, moment_sum = kZeroVec;
  for (std::size_t b = lo_block; b < hi_block; ++b) {
    std::array<Vec, kVecPerBlock> mu{};
    for (std::size_t t = 0; t < s.term_count; ++t) {
      if (!(s.activation[t] > 0) || b < plan.support_begin[o][t] || b >= plan.support_end[o][t]) {
        continue;
      }
      const Vec level = splat(s.activation[t]);
      const Scalar* row = s.rows + t * s.stride + b * kBlock;
      for (std::size_t v = 0; v < kVecPerBlock; ++v) {
        const Vec m = load(row + v * kLanes);
        mu[v] = vmax(mu[v], clip ? vmin(level, m) : level * m);
      }
    }
    Vec block_area = kZeroVec, block_moment = kZeroVec;
    for (std::size_t v = 0; v < kVecPerBlock; ++v) {
      block_area += mu[v];
      block_moment += mu[v] * in_block[v];
    }
    area_sum += block_area;
    moment_sum += block_moment + splat(static_cast<Scalar>(b * kBlock)) * block_area;
  }
  Scalar a = hsum(area_sum), w = hsum(moment_sum);
  if (weighting == SampleWeighting::kTrapezoid) {
    const Scalar first_mu = s.sample(0), last_mu = s.sample(g.n - 1);
    a -= Scalar(0.5) * (first_mu + last_mu);
    w -= Scalar(0.5) * static_cast<Scalar>(g.n - 1) * last_mu;
  }
  if (!(a > 0)) return {};
  return {g.lo + g.step * (w / a + g.offset), false};
}

// Bisector. kPoint / kTrapezoid: first x_k whose cumulative (point or trapezoid) area reaches
// half the total (MATLAB's defuzz). kMidpoint: fuzzylite's two-sided sweep.
Defuzzified bisector(const SampledSet& s, SampleWeighting weighting) {
  const Grid& g = s.grid;
  if (weighting == SampleWeighting::kMidpoint) {
    std::size_t left = 0, right = 0;
    Scalar left_area = 0, right_area = 0;
    Scalar x_left = g.lo, x_right = g.hi;
    const Scalar hi = g.hi;
    for (std::size_t k = 0; k < g.n; ++k) {
      if (left_area <= right_area) {
        x_left = g.lo + (static_cast<Scalar>(left) + Scalar(0.5)) * g.step;
        left_area += s.sample(left);
        ++left;
      } else {
        x_right = hi - (static_cast<Scalar>(right) + Scalar(0.5)) * g.step;
        right_area += s.sample(g.n - 1 - right);
        ++right;
      }
    }
    const Scalar total = left_area + right_area;
    if (!(total > 0)) return {};
    return {(left_area * x_right + right_area * x_left) / total, false};
  }
  std::array<Scalar, kBlock> mu{};
  Scalar total = 0;
  Scalar first_mu = 0, last_mu = 0;
  for (std::size_t first = 0; first < g.n; first += kBlock) {
    s.block(first, mu.data());
    for (std::size_t j = 0; j < kBlock; ++j) total += mu[j];
    if (first == 0) first_mu = mu[0];
    if (g.n - 1 - first < kBlock) last_mu = mu[g.n - 1 - first];
  }
  const bool trapezoid = weighting == SampleWeighting::kTrapezoid;
  if (trapezoid) total -= Scalar(0.5) * (first_mu + last_mu);
  if (!(total > 0)) return {};
  const Scalar half = total / Scalar(2);
  Scalar cumulative = 0, previous = 0;
  for (std::size_t first = 0; first < g.n; first += kBlock) {
    s.block(first, mu.data());
    for (std::size_t j = 0; j < kBlock && first + j < g.n; ++j) {
      const std::size_t i = first + j;
      if (trapezoid) {
        if (i > 0) cumulative += Scalar(0.5) * (previous + mu[j]);
        previous = mu[j];
      } else {
        cumulative += mu[j];
      }
      if (cumulative >= half) return {g.x(i), false};
    }
  }
  return {g.x(g.n - 1), false};
}

// Mean / smallest / largest of maximum over the samples.
Defuzzified maximum(const SampledSet& s, Defuzzifier method, SampleWeighting weighting) {
  const Grid& g = s.grid;
  std::array<Scalar, kBlock> mu{};
  Scalar best = 0;
  std::size_t first_max = 0, last_max = 0, count = 0;
  Scalar x_sum = 0;
  // fuzzylite's mean of maximum: the first plateau only.
  std::size_t plateau_end = 0;
  bool on_plateau = false;
  for (std::size_t first = 0; first < g.n; first += kBlock) {
    s.block(first, mu.data());
    for (std::size_t j = 0; j < kBlock && first + j < g.n; ++j) {
      const std::size_t i = first + j;
      const Scalar m = mu[j];
      if (m > best) {
        best = m;
        first_max = last_max = plateau_end = i;
        x_sum = g.x(i);
        count = 1;
        on_plateau = true;
      } else if (m == best && best > 0) {
        last_max = i;
        x_sum += g.x(i);
        ++count;
        if (on_plateau) plateau_end = i;
      } else {
        on_plateau = false;
      }
    }
  }
  if (!(best > 0)) return {};
  switch (method) {
    case Defuzzifier::kSmallestOfMaximum:
      return {g.x(first_max), false};
    case Defuzzifier::kLargestOfMaximum:
      return {g.x(last_max), false};
    default:
      break;
  }
  if (weighting == SampleWeighting::kMidpoint) {
    return {Scalar(0.5) * (g.x(first_max) + g.x(plateau_end)), false};
  }
  return {x_sum / static_cast<Scalar>(count), false};
}

static_assert(kMaxAntecedentsPerRule <= 8, "fold_rule unrolls the operands");

Scalar fire_folded(const Plan& plan, const Scalar* m, std::size_t r, RuleForm form) {
  const auto& idx = plan.rule_operands[r];
  Scalar v = m[idx[0]];
  switch (form) {
    case RuleForm::kAndMin:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = min_of(v, m[idx[k]]);
      return v;
    case RuleForm::kAndProduct:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = v * m[idx[k]];
      return v;
    case RuleForm::kOrMax:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = max_of(v, m[idx[k]]);
      return v;
    default: {
      const OrOperator op = form == RuleForm::kOrProbabilistic ? OrOperator::kProbabilisticOr
                                                               : OrOperator::kBoundedSum;
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = apply_or(op, v, m[idx[k]]);
      return v;
    }
  }
}

// ---- Fuzzification and rule firing --------------------------------------------------------

// Memberships of every input term, into the report and the flat operand array of the folded
// rules. Returns bit i set for each clamped input i.
std::uint32_t fuzzify(const System& system, std::span<const Scalar> inputs, EvalReport& report,
                      Scalar* fuzzified) {
  std::uint32_t clamped = 0;
  for (std::size_t i = 0; i < system.input_count; ++i) {
    const InputVariable& in = system.inputs[i];
    Scalar x = inputs[i];
    if (x < in.range.min || x > in.range.max) {
      x = x < in.range.min ? in.range.min : in.range.max;
      report.input_flags[i] = kInputClamped;
      clamped |= std::uint32_t{1} << i;
    }
    for (std::size_t t = 0; t < in.term_count; ++t) {
      const MembershipFunction& mf = in.terms[t].mf;
      // Gaussians (MATLAB's default input shape) inline, the same expression as membership().
      const Scalar d = x - mf.params[0];
      const Scalar mu = mf.kind == MembershipKind::kGaussian
                            ? std::exp((-d * d) / (Scalar(2) * mf.params[1] * mf.params[1]))
                            : membership(system, mf, x);
      report.input_membership[i][t] = mu;
      fuzzified[i * kMaxTermsPerVariable + t] = mu;
    }
  }
  return clamped;
}

// Term activations are the strongest rule per output term: exact for max aggregation because
// min(s, mu) and s * mu are monotone in s, and the report's view for every aggregation.
void activate(const Rule& rule, Scalar strength, EvalReport& report) {
  for (std::size_t c = 0; c < rule.consequent_count; ++c) {
    Scalar& a = report.term_activation[rule.consequents[c].variable][rule.consequents[c].term];
    a = max_of(a, strength);
  }
}

// FiringStrategy::kAndMinOneConsequent (the shipped shape): one branch-free pass, activations
// written through the precomputed slot.
void fire_and_min_one_consequent(const System& system, const Plan& plan, const Scalar* m,
                                 EvalReport& report) {
  constexpr std::size_t kSecond = kMaxAntecedentsPerRule > 1 ? 1 : 0;
  constexpr std::size_t kThird = kMaxAntecedentsPerRule > 2 ? 2 : kSecond;
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const auto& idx = plan.rule_operands[r];
    const Scalar v = min_of(min_of(m[idx[0]], m[idx[kSecond]]), m[idx[kThird]]);
    const Scalar strength = system.rules[r].weight * v;
    report.rule_strength[r] = strength;
    const std::uint8_t slot = plan.rule_slot[r];
    Scalar& a = report.term_activation[slot >> 4][slot & 15u];
    a = max_of(a, strength);
  }
}

// FiringStrategy::kAndMin: every rule an AND = min chain of plain terms, branch-free.
void fire_and_min(const System& system, const Plan& plan, const Scalar* m, EvalReport& report) {
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const auto& idx = plan.rule_operands[r];
    Scalar v = m[idx[0]];
    for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = min_of(v, m[idx[k]]);
    const Scalar strength = system.rules[r].weight * v;
    report.rule_strength[r] = strength;
    activate(system.rules[r], strength, report);
  }
}

// FiringStrategy::kPerRule: each rule folded where it can be, by its RPN otherwise.
void fire_per_rule(const System& system, const Plan& plan, const Scalar* m, EvalReport& report) {
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const Rule& rule = system.rules[r];
    const RuleForm form = plan.rule_form[r];
    const Scalar strength =
        rule.weight * (form != RuleForm::kRpn ? fire_folded(plan, m, r, form)
                                              : fire(rule, system.blocks[rule.block], report));
    report.rule_strength[r] = strength;
    activate(rule, strength, report);
  }
}

// ---- One function per output strategy ------------------------------------------------------

bool any_active(const OutputVariable& out, const std::array<Scalar, kMaxTermsPerVariable>& a) {
  bool any = false;
  for (std::size_t t = 0; t < out.term_count; ++t) any = any || a[t] > 0;
  return any;
}

// The aggregated set of output o as contributions: one per active term when clipping per term
// is exact, else one per firing rule conclusion. False (set unfilled) when no term is active.
bool aggregated_set(const System& system, const Plan& plan, const EvalReport& report, std::size_t o,
                    detail::AggregatedSet& set) {
  const OutputVariable& out = system.outputs[o];
  if (!any_active(out, report.term_activation[o])) return false;
  set.system = &system;
  set.count = 0;
  if (plan.clip_per_term[o] != 0) {
    set.aggregation = Aggregation::kMax;
    for (std::size_t t = 0; t < out.term_count; ++t) {
      const Scalar a = report.term_activation[o][t];
      if (a > 0) {
        set.contributions[set.count++] = {&out.terms[t].mf, a, plan.implication[o], Hedge::kNone,
                                          false};
      }
    }
    return true;
  }
  detail::for_each_conclusion(
      system, o, [&](std::size_t r, const RuleBlock& block, const Consequent& con) {
        set.aggregation = block.aggregation;
        const Scalar strength = report.rule_strength[r];
        if (strength > 0) {
          set.contributions[set.count++] = {&out.terms[con.term].mf, strength, block.implication,
                                            con.hedge, con.negated};
        }
        return true;
      });
  return true;
}

// OutputStrategy::kWeightedAverage: per rule, as MATLAB's wtaver and fuzzylite's
// WeightedAverage.
Defuzzified weighted_average(const System& system, const EvalReport& report, std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  Scalar weights = 0, sum = 0;
  detail::for_each_conclusion(system, o,
                              [&](std::size_t r, const RuleBlock&, const Consequent& con) {
                                const Scalar w = report.rule_strength[r];
                                sum += w * out.terms[con.term].mf.params[0];
                                weights += w;
                                return true;
                              });
  if (!(weights > 0)) return {};
  return {sum / weights, false};
}

Defuzzified from_moments(const detail::Moments& m) {
  if (!(m.area > 0)) return {};
  return {m.moment / m.area, false};
}

// OutputStrategy::kExactTable: the exact centroid from the table reset() wrote
// (linear_envelope.h).
Defuzzified exact_table(const System& system, const Plan& plan, const EvalReport& report,
                        std::size_t o) {
  const auto& activation = report.term_activation[o];
  if (!any_active(system.outputs[o], activation)) return {};
  return from_moments(detail::exact_table_moments(plan.term_samples.data() + plan.samples_offset[o],
                                                  plan.exact_groups[o], activation.data()));
}

// OutputStrategy::kExactGeneral: breakpoints of the aggregated set, closed form between them
// where it is linear, Gauss-Kronrod where it is not (aggregate.h).
Defuzzified exact_general(const System& system, const Plan& plan, const EvalReport& report,
                          std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  detail::AggregatedSet set;
  if (!aggregated_set(system, plan, report, o, set)) return {};
  return from_moments(detail::exact_moments(set, out.range.min, out.range.max));
}

// The cached rows of output o as a SampledSet (max of clipped or scaled rows).
SampledSet cached_set(const System& system, const Plan& plan, const EvalReport& report,
                      std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  SampledSet sampled;
  sampled.grid = grid_of(out);
  sampled.cached_fast = true;
  sampled.implication = plan.implication[o];
  sampled.rows = plan.term_samples.data() + plan.samples_offset[o];
  sampled.stride = padded(out.sample_count);
  sampled.activation = report.term_activation[o].data();
  sampled.term_count = out.term_count;
  return sampled;
}

// OutputStrategy::kCentroidCached: the vector loop over the cached rows.
Defuzzified centroid_from_cache(const System& system, const Plan& plan, const EvalReport& report,
                                std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  if (!any_active(out, report.term_activation[o])) return {};
  return centroid_cached(cached_set(system, plan, report, o), plan, o, out.weighting);
}

// OutputStrategy::kCentroidLinear: the sampled centroid of clipped or scaled piecewise-linear
// terms piece by piece (linear_envelope.h), instead of sample by sample.
Defuzzified centroid_linear(const System& system, const Plan& plan, const EvalReport& report,
                            std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  const auto& activation = report.term_activation[o];
  const bool cached = plan.samples_count[o] != 0;
  std::array<detail::LinearTerm, kMaxTermsPerVariable> terms;
  std::size_t count = 0;
  for (std::size_t t = 0; t < out.term_count; ++t) {
    if (!(activation[t] > 0)) continue;
    terms[count++] = {
        &out.terms[t].mf, activation[t],
        cached ? plan.term_samples.data() + plan.samples_offset[o] + t * padded(out.sample_count)
               : nullptr};
  }
  if (count == 0) return {};
  const Grid g = grid_of(out);
  detail::SampleGrid grid;
  grid.lo = g.lo;
  grid.step = g.step;
  grid.offset = g.offset;
  grid.n = g.n;
  grid.trapezoid = out.weighting == SampleWeighting::kTrapezoid;
  const detail::SampleSums sums =
      detail::linear_sample_sums(system, terms.data(), count, plan.implication[o], grid, g.hi);
  if (!(sums.area > 0)) return {};
  return {g.lo + g.step * (sums.moment / sums.area + g.offset), false};
}

Defuzzified sampled_method(const SampledSet& sampled, const OutputVariable& out) {
  switch (out.defuzzifier) {
    case Defuzzifier::kCentroid:
      return centroid(sampled, out.weighting);
    case Defuzzifier::kBisector:
      return bisector(sampled, out.weighting);
    default:
      return maximum(sampled, out.defuzzifier, out.weighting);
  }
}

// OutputStrategy::kSampledCached: bisector and maxima over the cached rows.
Defuzzified sampled_from_cache(const System& system, const Plan& plan, const EvalReport& report,
                               std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  if (!any_active(out, report.term_activation[o])) return {};
  return sampled_method(cached_set(system, plan, report, o), out);
}

// OutputStrategy::kSampledGeneral: any sampled method, the aggregated set evaluated at each
// sample.
Defuzzified sampled_general(const System& system, const Plan& plan, const EvalReport& report,
                            std::size_t o) {
  const OutputVariable& out = system.outputs[o];
  detail::AggregatedSet set;
  if (!aggregated_set(system, plan, report, o, set)) return {};
  SampledSet sampled;
  sampled.set = &set;
  sampled.grid = grid_of(out);
  return sampled_method(sampled, out);
}

Defuzzified defuzzify(const System& system, const Plan& plan, const EvalReport& report,
                      std::size_t o) {
  switch (plan.output_strategy[o]) {
    case OutputStrategy::kWeightedAverage:
      return weighted_average(system, report, o);
    case OutputStrategy::kExactTable:
      return exact_table(system, plan, report, o);
    case OutputStrategy::kExactGeneral:
      return exact_general(system, plan, report, o);
    case OutputStrategy::kCentroidCached:
      return centroid_from_cache(system, plan, report, o);
    case OutputStrategy::kCentroidLinear:
      return centroid_linear(system, plan, report, o);
    case OutputStrategy::kSampledCached:
      return sampled_from_cache(system, plan, report, o);
    case OutputStrategy::kSampledGeneral:
      return sampled_general(system, plan, report, o);
  }
  return {};
}

}  // namespace

EvalStatus evaluate(const System& system, Workspace& ws, std::span<const Scalar> inputs,
                    std::span<Scalar> outputs) {
  using Access = detail::WorkspaceAccess;
  const Plan& plan = Access::plan(ws);
  if (plan.system != &system) return EvalStatus::kNotReset;
  if (inputs.size() != system.input_count || outputs.size() < system.output_count) {
    return EvalStatus::kArityMismatch;
  }
  EvalReport& report = Access::report(ws);
  detail::Scratch& scratch = Access::scratch(ws);
  // Refuse NaN/inf before any arithmetic: the outputs keep their last good values.
  bool finite = true;
  for (std::size_t i = 0; i < system.input_count; ++i) {
    const bool ok = std::isfinite(inputs[i]);
    report.input_flags[i] = ok ? 0 : kInputNotFinite;
    finite = finite && ok;
  }
  if (!finite) {
    for (std::size_t o = 0; o < system.output_count; ++o) report.output_flags[o] = 0;
    return EvalStatus::kInputNotFinite;
  }

  const std::uint32_t clamped = fuzzify(system, inputs, report, scratch.fuzzified.data());
  for (std::size_t o = 0; o < system.output_count; ++o) report.term_activation[o].fill(0);
  switch (plan.firing) {
    case detail::FiringStrategy::kAndMinOneConsequent:
      fire_and_min_one_consequent(system, plan, scratch.fuzzified.data(), report);
      break;
    case detail::FiringStrategy::kAndMin:
      fire_and_min(system, plan, scratch.fuzzified.data(), report);
      break;
    case detail::FiringStrategy::kPerRule:
      fire_per_rule(system, plan, scratch.fuzzified.data(), report);
      break;
  }

  for (std::size_t o = 0; o < system.output_count; ++o) {
    const OutputVariable& out = system.outputs[o];
    std::uint8_t flags = (clamped & plan.output_inputs[o]) != 0 ? kOutputInputClamped : 0;
    const Defuzzified result = defuzzify(system, plan, report, o);
    Scalar value = result.value;
    if (result.empty) {
      flags |= any_active(out, report.term_activation[o]) ? kOutputZeroArea : kOutputNoRuleFired;
      value = out.default_policy == DefaultPolicy::kKeepLast ? scratch.last_output[o]
                                                             : detail::default_of(out);
    }
    outputs[o] = value;
    scratch.last_output[o] = value;
    report.output_flags[o] = flags;
  }
  return EvalStatus::kOk;
}

}  // namespace stiffis::fuzzy
