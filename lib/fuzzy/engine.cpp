// evaluate(): fuzzify each input once, fire every rule once (RPN over the memberships), then per
// output build the aggregated set and defuzzify it. The sampled defuzzifiers run in fixed blocks
// of kSampleBlock samples over term samples cached by reset(), so the inner loops have constant
// trip counts and vectorise.

#include "fuzzy/engine.h"

#include <cmath>

#include "fuzzy/aggregate.h"
#include "fuzzy/membership.h"
#include "fuzzy/operators.h"

namespace stiffis::fuzzy {
namespace {

constexpr std::size_t kBlock = kSampleBlock;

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
  void block(std::size_t first, Scalar* mu) const {
    if (cached_fast) {
      for (std::size_t j = 0; j < kBlock; ++j) mu[j] = 0;
      for (std::size_t t = 0; t < term_count; ++t) {
        const Scalar a = activation[t];
        const Scalar* row = rows + t * stride + first;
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

}  // namespace

void reset(const System& system, Workspace& ws) {
  ws.rule_strength.fill(0);
  ws.input_flags.fill(0);
  ws.output_flags.fill(0);
  for (auto& row : ws.input_membership) row.fill(0);
  for (auto& row : ws.term_activation) row.fill(0);
  ws.samples_count.fill(0);
  ws.samples_offset.fill(0);
  ws.output_inputs.fill(0);
  std::size_t used = 0;
  for (std::size_t o = 0; o < system.output_count && o < kMaxOutputs; ++o) {
    const OutputVariable& out = system.outputs[o];
    ws.last_output[o] = default_of(out);
    ws.samples_weighting[o] = out.weighting;
    if (!is_sampled(out.defuzzifier) || out.sample_count < 2) continue;
    const std::size_t need = padded(out.sample_count) * out.term_count;
    if (used + need > kSampleCacheScalars) continue;
    fill_cache(system, out, ws.term_samples.data() + used);
    ws.samples_offset[o] = static_cast<std::uint16_t>(used);
    ws.samples_count[o] = out.sample_count;
    used += need;
  }
  for (std::size_t r = 0; r < system.rule_count && r < kMaxRules; ++r) {
    const Rule& rule = system.rules[r];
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
      ws.input_membership[i][t] = membership(system, in.terms[t].mf, x);
    }
  }

  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const Rule& rule = system.rules[r];
    ws.rule_strength[r] = rule.weight * fire(rule, system.blocks[rule.block], ws);
  }

  const bool prepared = ws.prepared == &system;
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
    } else {
      // Build the aggregated set: per-term activations for the max fast path, else one
      // contribution per firing rule in rule order.
      detail::AggregatedSet set;
      set.system = &system;
      auto& activation = ws.term_activation[o];
      for (std::size_t t = 0; t < out.term_count; ++t) activation[t] = 0;
      bool fast = true;
      bool first = true;
      Implication implication = Implication::kMin;
      for (std::size_t r = 0; r < system.rule_count; ++r) {
        const Rule& rule = system.rules[r];
        const RuleBlock& block = system.blocks[rule.block];
        for (std::size_t c = 0; c < rule.consequent_count; ++c) {
          const Consequent& con = rule.consequents[c];
          if (con.variable != o) continue;
          if (first) {
            set.aggregation = block.aggregation;
            implication = block.implication;
            first = false;
          }
          fast = fast && block.aggregation == Aggregation::kMax &&
                 block.implication == implication && !con.negated && con.hedge == Hedge::kNone;
          const Scalar strength = ws.rule_strength[r];
          if (con.term < kMaxTermsPerVariable) {
            activation[con.term] = max_of(activation[con.term], strength);
          }
          if (strength > 0) {
            set.contributions[set.count++] = {&out.terms[con.term].mf, strength, block.implication,
                                              con.hedge, con.negated};
          }
        }
      }
      if (fast) {
        set.count = 0;
        for (std::size_t t = 0; t < out.term_count; ++t) {
          if (activation[t] > 0) {
            set.contributions[set.count++] = {&out.terms[t].mf, activation[t], implication,
                                              Hedge::kNone, false};
          }
        }
      }
      if (set.count > 0) {
        if (out.defuzzifier == Defuzzifier::kCentroidExact) {
          const detail::Moments m = detail::exact_moments(set, out.range.min, out.range.max);
          if (m.area > 0) result = {m.moment / m.area, false};
        } else {
          SampledSet sampled;
          sampled.set = &set;
          sampled.grid = grid_of(out);
          sampled.cached_fast = fast && prepared && ws.samples_count[o] == out.sample_count &&
                                ws.samples_weighting[o] == out.weighting;
          sampled.implication = implication;
          sampled.rows = ws.term_samples.data() + ws.samples_offset[o];
          sampled.stride = padded(out.sample_count);
          sampled.activation = activation.data();
          sampled.term_count = out.term_count;
          switch (out.defuzzifier) {
            case Defuzzifier::kCentroid:
              result = centroid(sampled, out.weighting);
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
      flags |= kOutputNoRuleFired;
      value = out.default_policy == DefaultPolicy::kKeepLast ? ws.last_output[o] : default_of(out);
    }
    outputs[o] = value;
    ws.last_output[o] = value;
    ws.output_flags[o] = flags;
  }
  return EvalStatus::kOk;
}

}  // namespace stiffis::fuzzy
