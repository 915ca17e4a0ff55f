// evaluate(): fuzzify each input once, fire every rule once (RPN over the memberships), then per
// output build the aggregated set and defuzzify it. The sampled defuzzifiers run in fixed blocks
// of kSampleBlock samples over term samples cached by reset(), so the inner loops have constant
// trip counts and vectorise.

#include <stiffis/fuzzy/engine.h>

#include <cmath>
#include <cstring>

#include "aggregate.h"
#include "linear_envelope.h"
#include <stiffis/fuzzy/membership.h>
#include <stiffis/fuzzy/operators.h>

namespace stiffis::fuzzy {
namespace {

constexpr std::size_t kBlock = kSampleBlock;
// Cached sample counts from which the closed-form sampled centroid beats the vector loop
// (measured with callgrind on the shipped system: the loop costs ~15 instructions a sample).
constexpr std::uint32_t kClosedFormMinSamples = 256;

std::size_t padded(std::size_t n) {
  return (n + kBlock - 1) / kBlock * kBlock;
}

// The sample grid of a sampled defuzzifier: x_i = lo + (i + offset) * step.
struct Grid {
  Scalar lo = 0;
  Scalar hi = 0;
  Scalar step = 0;
  Scalar offset = 0;
  std::uint32_t n = 0;
  [[nodiscard]] Scalar x(std::size_t i) const {
    return lo + (static_cast<Scalar>(i) + offset) * step;
  }
};

Grid grid_of(const OutputVariable& out) {
  Grid g;
  g.lo = out.range.min;
  g.hi = out.range.max;
  g.n = out.sample_count;
  if (out.weighting == SampleWeighting::kMidpoint) {
    g.step = (out.range.max - out.range.min) / static_cast<Scalar>(g.n);
    g.offset = Scalar(0.5);
  } else {
    g.step = (out.range.max - out.range.min) / static_cast<Scalar>(g.n - 1);
  }
  return g;
}

bool is_sampled(Defuzzifier d) {
  return d != Defuzzifier::kCentroidExact && d != Defuzzifier::kWeightedAverage;
}

Scalar default_of(const OutputVariable& out) {
  return out.default_policy == DefaultPolicy::kValue ? out.default_value
                                                     : (out.range.min + out.range.max) / Scalar(2);
}

// Antecedent of one rule, in RPN over the fuzzified inputs.
Scalar fire(const Rule& rule, const RuleBlock& block, const Workspace& ws) {
  std::array<Scalar, kMaxRuleTokens> stack;
  std::size_t top = 0;
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const RuleToken& tok = rule.tokens[k];
    switch (tok.kind) {
      case TokenKind::kTerm:
        stack[top++] = apply_hedge(tok.hedge, ws.input_membership[tok.variable][tok.term]);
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

// 16-byte vectors of Scalar (GCC/Clang vector extension): the baseline SIMD width of x86-64
// (SSE2) and AArch64 (NEON), plain scalar code elsewhere. 2 doubles or 4 floats.
constexpr std::size_t kLanes = 16 / sizeof(Scalar);
using Vec = Scalar __attribute__((vector_size(kLanes * sizeof(Scalar))));
static_assert(kBlock % kLanes == 0);
constexpr std::size_t kVecPerBlock = kBlock / kLanes;

Vec load(const Scalar* p) {
  Vec v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
Vec splat(Scalar a) {
  return Vec{} + a;
}
constexpr Vec kZeroVec{};
Vec vmax(Vec a, Vec b) {
  return a < b ? b : a;
}
Vec vmin(Vec a, Vec b) {
  return b < a ? b : a;
}
Scalar hsum(Vec v) {
  Scalar s = 0;
  for (std::size_t k = 0; k < kLanes; ++k) s += v[k];
  return s;
}

// The default configuration's hot path: centroid of max-aggregated, per-term clipped (or
// scaled) cached rows, skipping blocks outside every active term's support. Sums mu_i and
// i mu_i; sum x_i mu_i / sum mu_i = lo + step (sum i mu_i / sum mu_i + offset).
Defuzzified centroid_cached(const SampledSet& s, const Workspace& ws, std::size_t o,
                            SampleWeighting weighting) {
  const Grid& g = s.grid;
  // Only the blocks in the union of the active terms' supports can hold mass.
  std::size_t lo_block = ~std::size_t{0}, hi_block = 0;
  for (std::size_t t = 0; t < s.term_count; ++t) {
    if (!(s.activation[t] > 0) || ws.support_begin[o][t] >= ws.support_end[o][t]) continue;
    lo_block = ws.support_begin[o][t] < lo_block ? ws.support_begin[o][t] : lo_block;
    hi_block = ws.support_end[o][t] > hi_block ? ws.support_end[o][t] : hi_block;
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
      if (!(s.activation[t] > 0) || b < ws.support_begin[o][t] || b >= ws.support_end[o][t]) {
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

// Cache rows of output o: row t holds m_t(x_i), i < N, then zeros up to the padded stride.
void fill_cache(const System& system, const OutputVariable& out, Scalar* rows) {
  const Grid g = grid_of(out);
  const std::size_t stride = padded(g.n);
  for (std::size_t t = 0; t < out.term_count; ++t) {
    for (std::size_t i = 0; i < stride; ++i) {
      rows[t * stride + i] = i < g.n ? membership(system, out.terms[t].mf, g.x(i)) : Scalar(0);
    }
  }
}

constexpr std::size_t kOneSlot = kMaxInputs * kMaxTermsPerVariable;  // fuzzified[] == 1
constexpr std::size_t kZeroSlot = kOneSlot + 1;                      // fuzzified[] == 0

// The folded form of a rule (see Workspace::rule_form), or 0 for the general RPN.
std::uint8_t rule_form_of(const Rule& rule, const RuleBlock& block) {
  if (rule.token_count == 0 || rule.token_count % 2 == 0) return 0;
  if ((std::size_t{rule.token_count} + 1) / 2 > kMaxAntecedentsPerRule) return 0;
  TokenKind op = TokenKind::kAnd;
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const RuleToken& tok = rule.tokens[k];
    const bool want_term = k == 0 || k % 2 == 1;
    if (want_term) {
      if (tok.kind != TokenKind::kTerm || tok.hedge != Hedge::kNone) return 0;
    } else {
      if (tok.kind != TokenKind::kAnd && tok.kind != TokenKind::kOr) return 0;
      if (k == 2) op = tok.kind;
      if (tok.kind != op) return 0;
    }
  }
  if (op == TokenKind::kAnd) {
    // Padding with 1 is exact for min and product, not for the bounded difference.
    if (block.and_operator == AndOperator::kMin) return 1;
    if (block.and_operator == AndOperator::kProduct) return 2;
    return 0;
  }
  switch (block.or_operator) {
    case OrOperator::kMax:
      return 3;
    case OrOperator::kProbabilisticOr:
      return 4;
    case OrOperator::kBoundedSum:
      return 5;
  }
  return 0;
}

static_assert(kMaxAntecedentsPerRule <= 8, "fold_rule unrolls the operands");

Scalar fire_folded(const Workspace& ws, std::size_t r, std::uint8_t form) {
  const Scalar* m = ws.fuzzified.data();
  const auto& idx = ws.rule_operands[r];
  Scalar v = m[idx[0]];
  switch (form) {
    case 1:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = min_of(v, m[idx[k]]);
      return v;
    case 2:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = v * m[idx[k]];
      return v;
    case 3:
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = max_of(v, m[idx[k]]);
      return v;
    default: {
      const OrOperator op = form == 4 ? OrOperator::kProbabilisticOr : OrOperator::kBoundedSum;
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = apply_or(op, v, m[idx[k]]);
      return v;
    }
  }
}

// Static properties of output o's rules (see Workspace::output_clip_per_term).
bool clip_per_term(const System& system, std::size_t o, Implication& implication) {
  bool first = true;
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const Rule& rule = system.rules[r];
    const RuleBlock& block = system.blocks[rule.block];
    for (std::size_t c = 0; c < rule.consequent_count; ++c) {
      const Consequent& con = rule.consequents[c];
      if (con.variable != o) continue;
      if (first) {
        implication = block.implication;
        first = false;
      }
      if (block.aggregation != Aggregation::kMax || block.implication != implication ||
          con.negated || con.hedge != Hedge::kNone) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

void reset(const System& system, Workspace& ws) {
  ws.rule_strength.fill(0);
  ws.input_flags.fill(0);
  ws.output_flags.fill(0);
  for (auto& row : ws.input_membership) row.fill(0);
  for (auto& row : ws.term_activation) row.fill(0);
  ws.samples_count.fill(0);
  ws.samples_offset.fill(0);
  ws.exact_groups.fill(0);
  ws.output_inputs.fill(0);
  ws.rule_form.fill(0);
  ws.fuzzified.fill(0);
  ws.fuzzified[kOneSlot] = 1;
  ws.fuzzified[kZeroSlot] = 0;
  ws.output_clip_per_term.fill(0);
  std::size_t used = 0;
  for (std::size_t o = 0; o < system.output_count && o < kMaxOutputs; ++o) {
    const OutputVariable& out = system.outputs[o];
    ws.last_output[o] = default_of(out);
    ws.samples_weighting[o] = out.weighting;
    Implication implication = Implication::kMin;
    ws.output_clip_per_term[o] = clip_per_term(system, o, implication) ? 1 : 0;
    ws.output_implication[o] = implication;
    if (out.defuzzifier == Defuzzifier::kCentroidExact) {
      // Clipped terms of max-aggregated rules: the exact centroid's table where it fits.
      if (ws.output_clip_per_term[o] == 0 || implication != Implication::kMin) continue;
      std::size_t groups = 0;
      const std::size_t need = detail::prepare_exact_table(
          system, out, ws.term_samples.data() + used, kSampleCacheScalars - used, groups);
      if (need == 0) continue;
      ws.samples_offset[o] = static_cast<std::uint16_t>(used);
      ws.exact_groups[o] = static_cast<std::uint16_t>(groups);
      used += need;
      continue;
    }
    if (!is_sampled(out.defuzzifier) || out.sample_count < 2) continue;
    const std::size_t need = padded(out.sample_count) * out.term_count;
    if (used + need > kSampleCacheScalars) continue;
    const Scalar* rows = ws.term_samples.data() + used;
    fill_cache(system, out, ws.term_samples.data() + used);
    const std::size_t stride = padded(out.sample_count);
    for (std::size_t t = 0; t < out.term_count; ++t) {
      std::size_t begin = stride, end = 0;
      for (std::size_t i = 0; i < stride; ++i) {
        if (rows[t * stride + i] > 0) {
          begin = i < begin ? i : begin;
          end = i + 1;
        }
      }
      ws.support_begin[o][t] = static_cast<std::uint16_t>(begin / kBlock);
      ws.support_end[o][t] =
          static_cast<std::uint16_t>(begin < end ? (end + kBlock - 1) / kBlock : 0);
    }
    ws.samples_offset[o] = static_cast<std::uint16_t>(used);
    ws.samples_count[o] = out.sample_count;
    used += need;
  }
  for (std::size_t r = 0; r < system.rule_count && r < kMaxRules; ++r) {
    const Rule& rule = system.rules[r];
    const std::uint8_t form =
        rule.block < system.block_count ? rule_form_of(rule, system.blocks[rule.block]) : 0;
    ws.rule_form[r] = form;
    ws.rule_operands[r].fill(static_cast<std::uint8_t>(form <= 2 ? kOneSlot : kZeroSlot));
    for (std::size_t k = 0; form != 0 && k < rule.token_count; k += (k == 0 ? 1 : 2)) {
      ws.rule_operands[r][k == 0 ? 0 : (k + 1) / 2] = static_cast<std::uint8_t>(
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
        ws.output_inputs[rule.consequents[c].variable] |= inputs;
      }
    }
  }
  ws.rules_form = system.rule_count > 0 ? ws.rule_form[0] : std::uint8_t{0};
  for (std::size_t r = 1; r < system.rule_count && r < kMaxRules; ++r) {
    if (ws.rule_form[r] != ws.rules_form) ws.rules_form = 0;
  }
  ws.rules_single_consequent = 1;
  std::size_t operands = 1;
  for (std::size_t r = 0; r < system.rule_count && r < kMaxRules; ++r) {
    const Rule& rule = system.rules[r];
    const std::size_t terms = (std::size_t{rule.token_count} + 1) / 2;
    operands = terms > operands ? terms : operands;
    if (rule.consequent_count != 1) {
      ws.rules_single_consequent = 0;
      continue;
    }
    ws.rule_slot[r] =
        static_cast<std::uint8_t>(rule.consequents[0].variable << 4 | rule.consequents[0].term);
  }
  ws.rules_operand_count = static_cast<std::uint8_t>(
      operands < kMaxAntecedentsPerRule ? operands : kMaxAntecedentsPerRule);
  ws.prepared = &system;
}

EvalStatus evaluate(const System& system, Workspace& ws, std::span<const Scalar> inputs,
                    std::span<Scalar> outputs) {
  if (inputs.size() != system.input_count || outputs.size() < system.output_count) {
    return EvalStatus::kArityMismatch;
  }
  // Refuse NaN/inf before any arithmetic: the outputs keep their last good values.
  bool finite = true;
  for (std::size_t i = 0; i < system.input_count; ++i) {
    const bool ok = std::isfinite(inputs[i]);
    ws.input_flags[i] = ok ? 0 : kInputNotFinite;
    finite = finite && ok;
  }
  if (!finite) {
    for (std::size_t o = 0; o < system.output_count; ++o) ws.output_flags[o] = 0;
    return EvalStatus::kInputNotFinite;
  }

  std::uint32_t clamped = 0;
  for (std::size_t i = 0; i < system.input_count; ++i) {
    const InputVariable& in = system.inputs[i];
    Scalar x = inputs[i];
    if (x < in.range.min || x > in.range.max) {
      x = x < in.range.min ? in.range.min : in.range.max;
      ws.input_flags[i] = kInputClamped;
      clamped |= std::uint32_t{1} << i;
    }
    for (std::size_t t = 0; t < in.term_count; ++t) {
      const MembershipFunction& mf = in.terms[t].mf;
      // Gaussians (MATLAB's default input shape) inline, the same expression as membership().
      const Scalar d = x - mf.params[0];
      const Scalar mu = mf.kind == MembershipKind::kGaussian
                            ? std::exp((-d * d) / (Scalar(2) * mf.params[1] * mf.params[1]))
                            : membership(system, mf, x);
      ws.input_membership[i][t] = mu;
      ws.fuzzified[i * kMaxTermsPerVariable + t] = mu;
    }
  }

  // Term activations: the strongest rule per output term (exact for max aggregation because
  // min(s, mu) and s * mu are monotone in s); also the introspection view.
  const bool prepared = ws.prepared == &system;
  for (std::size_t o = 0; o < system.output_count; ++o) ws.term_activation[o].fill(0);
  auto activate = [&ws](const Rule& rule, Scalar strength) {
    for (std::size_t c = 0; c < rule.consequent_count; ++c) {
      Scalar& a = ws.term_activation[rule.consequents[c].variable][rule.consequents[c].term];
      a = max_of(a, strength);
    }
  };
  static_assert(kMaxOutputs <= 16 && kMaxTermsPerVariable <= 16, "rule_slot packs two nibbles");
  constexpr std::size_t kSecond = kMaxAntecedentsPerRule > 1 ? 1 : 0;
  constexpr std::size_t kThird = kMaxAntecedentsPerRule > 2 ? 2 : kSecond;
  if (prepared && ws.rules_form == 1 && ws.rules_single_consequent != 0 &&
      ws.rules_operand_count <= 3) {
    // The shipped shape (AND = min of up to three plain terms, one conclusion per rule): one
    // branch-free pass, activations written through the precomputed slot.
    const Scalar* m = ws.fuzzified.data();
    for (std::size_t r = 0; r < system.rule_count; ++r) {
      const auto& idx = ws.rule_operands[r];
      const Scalar v = min_of(min_of(m[idx[0]], m[idx[kSecond]]), m[idx[kThird]]);
      const Scalar strength = system.rules[r].weight * v;
      ws.rule_strength[r] = strength;
      const std::uint8_t slot = ws.rule_slot[r];
      Scalar& a = ws.term_activation[slot >> 4][slot & 15u];
      a = max_of(a, strength);
    }
  } else if (prepared && ws.rules_form == 1) {
    // The common case (AND = min over plain terms, e.g. the shipped system): branch-free.
    const Scalar* m = ws.fuzzified.data();
    for (std::size_t r = 0; r < system.rule_count; ++r) {
      const auto& idx = ws.rule_operands[r];
      Scalar v = m[idx[0]];
      for (std::size_t k = 1; k < kMaxAntecedentsPerRule; ++k) v = min_of(v, m[idx[k]]);
      const Scalar strength = system.rules[r].weight * v;
      ws.rule_strength[r] = strength;
      activate(system.rules[r], strength);
    }
  } else {
    for (std::size_t r = 0; r < system.rule_count; ++r) {
      const Rule& rule = system.rules[r];
      const std::uint8_t form = prepared ? ws.rule_form[r] : std::uint8_t{0};
      const Scalar strength = rule.weight * (form != 0 ? fire_folded(ws, r, form)
                                                       : fire(rule, system.blocks[rule.block], ws));
      ws.rule_strength[r] = strength;
      activate(rule, strength);
    }
  }

  for (std::size_t o = 0; o < system.output_count; ++o) {
    const OutputVariable& out = system.outputs[o];
    // Without reset() the input-to-output map is unknown: any clamped input flags every output.
    const std::uint32_t feeding = prepared ? ws.output_inputs[o] : ~std::uint32_t{0};
    std::uint8_t flags = (clamped & feeding) != 0 ? kOutputInputClamped : 0;
    Defuzzified result;
    if (out.defuzzifier == Defuzzifier::kWeightedAverage) {
      Scalar weights = 0, sum = 0;
      for (std::size_t r = 0; r < system.rule_count; ++r) {
        const Rule& rule = system.rules[r];
        for (std::size_t c = 0; c < rule.consequent_count; ++c) {
          if (rule.consequents[c].variable != o) continue;
          const Scalar w = ws.rule_strength[r];
          sum += w * out.terms[rule.consequents[c].term].mf.params[0];
          weights += w;
        }
      }
      if (weights > 0) result = {sum / weights, false};
    } else if (out.defuzzifier == Defuzzifier::kCentroidExact && prepared &&
               ws.exact_groups[o] != 0) {
      // The exact centroid from the table reset() prepared (linear_envelope.h).
      const auto& activation = ws.term_activation[o];
      bool any = false;
      for (std::size_t t = 0; t < out.term_count; ++t) any = any || activation[t] > 0;
      if (any) {
        const detail::Moments m = detail::exact_table_moments(
            ws.term_samples.data() + ws.samples_offset[o], ws.exact_groups[o], activation.data());
        if (m.area > 0) result = {m.moment / m.area, false};
      }
    } else {
      const auto& activation = ws.term_activation[o];
      Implication implication = Implication::kMin;
      const bool per_term =
          prepared ? ws.output_clip_per_term[o] != 0 : clip_per_term(system, o, implication);
      if (prepared) implication = ws.output_implication[o];
      bool any = false;
      for (std::size_t t = 0; t < out.term_count; ++t) any = any || activation[t] > 0;
      const bool cached = per_term && prepared && ws.samples_count[o] == out.sample_count &&
                          ws.samples_weighting[o] == out.weighting;
      // Max aggregation of clipped / scaled piecewise-linear terms: both centroids in closed
      // form, piece by piece (linear_envelope.h), instead of sample by sample.
      std::array<detail::LinearTerm, kMaxTermsPerVariable> linear_terms;
      std::size_t linear_count = 0;
      // The sampled centroid takes it when the samples are not cached or so many that the
      // piece walk (about 2,000 instructions for three clipped triangles, whatever N) is cheaper.
      const bool sampled_closed_form = out.defuzzifier == Defuzzifier::kCentroid &&
                                       (!cached || out.sample_count >= kClosedFormMinSamples);
      bool closed_form = any && per_term &&
                         (sampled_closed_form || out.defuzzifier == Defuzzifier::kCentroidExact);
      for (std::size_t t = 0; closed_form && t < out.term_count; ++t) {
        if (!(activation[t] > 0)) continue;
        closed_form = is_piecewise_linear(out.terms[t].mf.kind);
        linear_terms[linear_count++] = {
            &out.terms[t].mf, activation[t],
            cached ? ws.term_samples.data() + ws.samples_offset[o] + t * padded(out.sample_count)
                   : nullptr};
      }
      if (closed_form) {
        if (out.defuzzifier == Defuzzifier::kCentroidExact) {
          const detail::Moments m = detail::linear_exact_moments(
              system, linear_terms.data(), linear_count, implication, out.range.min, out.range.max);
          if (m.area > 0) result = {m.moment / m.area, false};
        } else {
          const Grid g = grid_of(out);
          detail::SampleGrid grid;
          grid.lo = g.lo;
          grid.step = g.step;
          grid.offset = g.offset;
          grid.n = g.n;
          grid.trapezoid = out.weighting == SampleWeighting::kTrapezoid;
          const detail::SampleSums sums = detail::linear_sample_sums(
              system, linear_terms.data(), linear_count, implication, grid, out.range.max);
          if (sums.area > 0) result = {g.lo + g.step * (sums.moment / sums.area + g.offset), false};
        }
      }
      // The aggregated set as contributions, unless the cached per-term path needs none.
      detail::AggregatedSet set;
      set.system = &system;
      if (any && !closed_form && !(cached && is_sampled(out.defuzzifier))) {
        if (per_term) {
          set.aggregation = Aggregation::kMax;
          for (std::size_t t = 0; t < out.term_count; ++t) {
            if (activation[t] > 0) {
              set.contributions[set.count++] = {&out.terms[t].mf, activation[t], implication,
                                                Hedge::kNone, false};
            }
          }
        } else {
          for (std::size_t r = 0; r < system.rule_count; ++r) {
            const Rule& rule = system.rules[r];
            const RuleBlock& block = system.blocks[rule.block];
            for (std::size_t c = 0; c < rule.consequent_count; ++c) {
              const Consequent& con = rule.consequents[c];
              if (con.variable != o) continue;
              set.aggregation = block.aggregation;
              const Scalar strength = ws.rule_strength[r];
              if (strength > 0) {
                set.contributions[set.count++] = {&out.terms[con.term].mf, strength,
                                                  block.implication, con.hedge, con.negated};
              }
            }
          }
        }
      }
      if (any && !closed_form) {
        if (out.defuzzifier == Defuzzifier::kCentroidExact) {
          const detail::Moments m = detail::exact_moments(set, out.range.min, out.range.max);
          if (m.area > 0) result = {m.moment / m.area, false};
        } else {
          SampledSet sampled;
          sampled.set = &set;
          sampled.grid = grid_of(out);
          sampled.cached_fast = cached;
          sampled.implication = implication;
          sampled.rows = ws.term_samples.data() + ws.samples_offset[o];
          sampled.stride = padded(out.sample_count);
          sampled.activation = activation.data();
          sampled.term_count = out.term_count;
          switch (out.defuzzifier) {
            case Defuzzifier::kCentroid:
              result = cached ? centroid_cached(sampled, ws, o, out.weighting)
                              : centroid(sampled, out.weighting);
              break;
            case Defuzzifier::kBisector:
              result = bisector(sampled, out.weighting);
              break;
            default:
              result = maximum(sampled, out.defuzzifier, out.weighting);
              break;
          }
        }
      }
    }
    Scalar value = result.value;
    if (result.empty) {
      bool fired = false;
      for (std::size_t t = 0; t < out.term_count; ++t)
        fired = fired || ws.term_activation[o][t] > 0;
      flags |= fired ? kOutputZeroArea : kOutputNoRuleFired;
      value = out.default_policy == DefaultPolicy::kKeepLast ? ws.last_output[o] : default_of(out);
    }
    outputs[o] = value;
    ws.last_output[o] = value;
    ws.output_flags[o] = flags;
  }
  return EvalStatus::kOk;
}

}  // namespace stiffis::fuzzy
