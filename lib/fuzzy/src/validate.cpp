// validate(): the semantic check every loader runs last. It must reject anything evaluate()
// cannot compute safely (division by zero, out-of-bounds index, stack underflow), and name the
// construct and its location so the user can fix the file.

#include <cmath>

#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy {
namespace {

static_assert(kMaxMagnitude == 1e12, "the point-list message states the bound");

bool finite(Scalar v) {
  return std::isfinite(v);
}

double d(Scalar v) {
  return static_cast<double>(v);
}

bool within_magnitude(Scalar v) {
  return d(v) >= -kMaxMagnitude && d(v) <= kMaxMagnitude;
}

// Indices of the parameters that are positions on the axis (not widths, slopes or sigmas).
struct Locations {
  std::array<std::size_t, 4> index{};
  std::size_t count = 0;
};

Locations locations_of(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::kTriangle:
      return {{0, 1, 2, 0}, 3};
    case MembershipKind::kTrapezoid:
      return {{0, 1, 2, 3}, 4};
    case MembershipKind::kGaussian:
    case MembershipKind::kSingleton:
      return {{0, 0, 0, 0}, 1};
    case MembershipKind::kGaussian2:
      return {{0, 2, 0, 0}, 2};
    case MembershipKind::kBell:
      return {{2, 0, 0, 0}, 1};
    case MembershipKind::kSigmoid:
      return {{1, 0, 0, 0}, 1};
    case MembershipKind::kPointList:
      break;
  }
  return {};
}

const char* kind_name(MembershipKind kind) {
  switch (kind) {
    case MembershipKind::kTriangle:
      return "triangle";
    case MembershipKind::kTrapezoid:
      return "trapezoid";
    case MembershipKind::kGaussian:
      return "gaussian";
    case MembershipKind::kGaussian2:
      return "two-sided gaussian";
    case MembershipKind::kBell:
      return "bell";
    case MembershipKind::kSigmoid:
      return "sigmoid";
    case MembershipKind::kSingleton:
      return "singleton";
    case MembershipKind::kPointList:
      return "point list";
  }
  return "?";
}

// `what` is e.g. "input 'stiffness'"; the term's own location is reported.
bool check_term(const System& s, const char* role, const Name& variable, const Term& term,
                Diagnostic& error) {
  const MembershipFunction& mf = term.mf;
  const auto& p = mf.params;
  const int vl = variable.length;
  const char* vn = variable.text.data();
  const int tl = term.name.length;
  const char* tn = term.name.text.data();
  if (term.name.length == 0 || term.name.length > kMaxNameLength) {
    error.set(term.where, "%s '%.*s' has a term without a valid name", role, vl, vn);
    return false;
  }
  if (static_cast<std::uint8_t>(mf.kind) > static_cast<std::uint8_t>(MembershipKind::kPointList)) {
    error.set(term.where, "term '%.*s' of %s '%.*s' has an unknown shape", tl, tn, role, vl, vn);
    return false;
  }
  std::size_t used = 0;
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      used = 3;
      break;
    case MembershipKind::kTrapezoid:
      used = 4;
      break;
    case MembershipKind::kGaussian:
      used = 2;
      break;
    case MembershipKind::kGaussian2:
      used = 4;
      break;
    case MembershipKind::kBell:
      used = 3;
      break;
    case MembershipKind::kSigmoid:
      used = 2;
      break;
    case MembershipKind::kSingleton:
      used = 1;
      break;
    case MembershipKind::kPointList:
      used = 0;
      break;
  }
  for (std::size_t i = 0; i < used; ++i) {
    if (!finite(p[i])) {
      error.set(term.where, "term '%.*s' of %s '%.*s': %s parameter %zu is not finite", tl, tn,
                role, vl, vn, kind_name(mf.kind), i + 1);
      return false;
    }
  }
  const Locations where = locations_of(mf.kind);
  for (std::size_t k = 0; k < where.count; ++k) {
    const std::size_t i = where.index[k];
    if (!within_magnitude(p[i])) {
      error.set(term.where, {exact_number(d(p[i])), general_number(kMaxMagnitude)},
                "term '%.*s' of %s '%.*s': %s parameter %zu = # is beyond +-#, where its "
                "moments would overflow",
                tl, tn, role, vl, vn, kind_name(mf.kind), i + 1);
      return false;
    }
  }
  const char* kn = kind_name(mf.kind);
  switch (mf.kind) {
    case MembershipKind::kTriangle:
      if (!(p[0] <= p[1] && p[1] <= p[2]) || !(p[0] < p[2])) {
        error.set(term.where, {exact_number(d(p[0])), exact_number(d(p[1])), exact_number(d(p[2]))},
                  "term '%.*s' of %s '%.*s': triangle needs a <= b <= c and a < c, got "
                  "(#, #, #)",
                  tl, tn, role, vl, vn);
        return false;
      }
      break;
    case MembershipKind::kTrapezoid:
      if (!(p[0] <= p[1] && p[1] <= p[2] && p[2] <= p[3]) || !(p[0] < p[3])) {
        error.set(term.where,
                  {exact_number(d(p[0])), exact_number(d(p[1])), exact_number(d(p[2])),
                   exact_number(d(p[3]))},
                  "term '%.*s' of %s '%.*s': trapezoid needs a <= b <= c <= d and a < d, got "
                  "(#, #, #, #)",
                  tl, tn, role, vl, vn);
        return false;
      }
      break;
    case MembershipKind::kGaussian:
      if (!(p[1] > 0)) {
        error.set(term.where, {exact_number(d(p[1]))},
                  "term '%.*s' of %s '%.*s': gaussian sigma must be > 0, got #", tl, tn, role, vl,
                  vn);
        return false;
      }
      break;
    case MembershipKind::kGaussian2:
      if (!(p[1] > 0) || !(p[3] > 0)) {
        error.set(term.where, {exact_number(d(p[1])), exact_number(d(p[3]))},
                  "term '%.*s' of %s '%.*s': two-sided gaussian sigmas must be > 0, got # "
                  "and #",
                  tl, tn, role, vl, vn);
        return false;
      }
      break;
    case MembershipKind::kBell:
      if (!(p[0] > 0) || !(p[1] > 0)) {
        error.set(term.where, {exact_number(d(p[0])), exact_number(d(p[1]))},
                  "term '%.*s' of %s '%.*s': bell width and slope must be > 0, got # and "
                  "#",
                  tl, tn, role, vl, vn);
        return false;
      }
      break;
    case MembershipKind::kSigmoid:
      if (p[0] == 0) {
        error.set(term.where, "term '%.*s' of %s '%.*s': sigmoid slope must not be 0", tl, tn, role,
                  vl, vn);
        return false;
      }
      break;
    case MembershipKind::kSingleton:
      break;
    case MembershipKind::kPointList: {
      if (mf.point_count < 2) {
        error.set(term.where, "term '%.*s' of %s '%.*s': point list needs at least 2 points", tl,
                  tn, role, vl, vn);
        return false;
      }
      const std::size_t end = std::size_t{mf.first_point} + mf.point_count;
      if (end > s.point_count || end > kMaxPoints) {
        error.set(term.where,
                  "term '%.*s' of %s '%.*s': points %u..%zu lie outside the point pool (%u used, "
                  "capacity %zu, STIFFIS_FUZZY_MAX_POINTS)",
                  tl, tn, role, vl, vn, unsigned{mf.first_point}, end, unsigned{s.point_count},
                  kMaxPoints);
        return false;
      }
      for (std::size_t i = mf.first_point; i < end; ++i) {
        const Point& pt = s.points[i];
        const std::size_t k = i - mf.first_point + 1;
        if (!finite(pt.x) || !finite(pt.y) || pt.y < 0 || pt.y > 1 || !within_magnitude(pt.x)) {
          error.set(term.where, {exact_number(d(pt.x)), exact_number(d(pt.y))},
                    "term '%.*s' of %s '%.*s': point %zu (#, #) needs x within +-1e12 "
                    "and y in [0, 1]",
                    tl, tn, role, vl, vn, k);
          return false;
        }
        if (i > mf.first_point && !(pt.x > s.points[i - 1].x)) {
          error.set(term.where, {exact_number(d(pt.x)), exact_number(d(s.points[i - 1].x))},
                    "term '%.*s' of %s '%.*s': point %zu has x = #, not above the previous "
                    "point's # (x must be strictly ascending)",
                    tl, tn, role, vl, vn, k);
          return false;
        }
      }
      break;
    }
  }
  (void)kn;
  return true;
}

template <typename Variable>
bool check_variable(const System& s, const char* role, const Variable& v, Diagnostic& error) {
  const int vl = v.name.length;
  const char* vn = v.name.text.data();
  if (v.name.length == 0 || v.name.length > kMaxNameLength) {
    error.set(v.where, "%s without a valid name", role);
    return false;
  }
  if (!finite(v.range.min) || !finite(v.range.max) || !(v.range.min < v.range.max)) {
    error.set(v.where, {exact_number(d(v.range.min)), exact_number(d(v.range.max))},
              "%s '%.*s': range (# .. #) must be finite with min < max", role, vl, vn);
    return false;
  }
  if (!within_magnitude(v.range.min) || !within_magnitude(v.range.max)) {
    error.set(
        v.where,
        {exact_number(d(v.range.min)), exact_number(d(v.range.max)), general_number(kMaxMagnitude)},
        "%s '%.*s': range (# .. #) goes beyond +-#, where its width and moments "
        "would overflow",
        role, vl, vn);
    return false;
  }
  if (v.term_count == 0) {
    error.set(v.where, "%s '%.*s' has no terms", role, vl, vn);
    return false;
  }
  if (v.term_count > kMaxTermsPerVariable) {
    error.set(v.where,
              "%s '%.*s' has %u terms, above the %zu a variable holds (STIFFIS_FUZZY_MAX_TERMS)",
              role, vl, vn, unsigned{v.term_count}, kMaxTermsPerVariable);
    return false;
  }
  for (std::size_t t = 0; t < v.term_count; ++t) {
    if (!check_term(s, role, v.name, v.terms[t], error)) return false;
    for (std::size_t u = 0; u < t; ++u) {
      if (v.terms[u].name.equals(v.terms[t].name.view())) {
        error.set(v.terms[t].where, "%s '%.*s' declares term '%.*s' twice", role, vl, vn,
                  int{v.terms[t].name.length}, v.terms[t].name.text.data());
        return false;
      }
    }
  }
  return true;
}

bool check_output(const System& s, const OutputVariable& o, Diagnostic& error) {
  if (!check_variable(s, "output", o, error)) return false;
  const int vl = o.name.length;
  const char* vn = o.name.text.data();
  if (static_cast<std::uint8_t>(o.defuzzifier) >
          static_cast<std::uint8_t>(Defuzzifier::kWeightedAverage) ||
      static_cast<std::uint8_t>(o.weighting) >
          static_cast<std::uint8_t>(SampleWeighting::kMidpoint) ||
      static_cast<std::uint8_t>(o.default_policy) >
          static_cast<std::uint8_t>(DefaultPolicy::kKeepLast)) {
    error.set(o.where, "output '%.*s' has an unknown defuzzifier, weighting or default", vl, vn);
    return false;
  }
  if (o.sample_count < 2 || o.sample_count > kMaxOutputSamples) {
    error.set(o.where, "output '%.*s': %u samples is outside [2, %zu] (STIFFIS_FUZZY_MAX_SAMPLES)",
              vl, vn, unsigned{o.sample_count}, kMaxOutputSamples);
    return false;
  }
  if (o.default_policy == DefaultPolicy::kValue && !finite(o.default_value)) {
    error.set(o.where, "output '%.*s': DEFAULT value is not finite", vl, vn);
    return false;
  }
  const bool weighted = o.defuzzifier == Defuzzifier::kWeightedAverage;
  for (std::size_t t = 0; t < o.term_count; ++t) {
    const Term& term = o.terms[t];
    const bool singleton = term.mf.kind == MembershipKind::kSingleton;
    if (weighted && !singleton) {
      error.set(term.where,
                "term '%.*s' of output '%.*s' is a %s, but the weighted-average (COGS) "
                "defuzzifier needs singleton terms",
                int{term.name.length}, term.name.text.data(), vl, vn, kind_name(term.mf.kind));
      return false;
    }
    if (!weighted && singleton) {
      error.set(term.where,
                "term '%.*s' of output '%.*s' is a singleton, which has no area: use the "
                "weighted-average (COGS) defuzzifier",
                int{term.name.length}, term.name.text.data(), vl, vn);
      return false;
    }
  }
  return true;
}

bool check_rule(const System& s, std::size_t index, const Rule& r, Diagnostic& error) {
  // Rules are named by their FCL number when they have one, else by position (1-based).
  const unsigned n = r.number != 0 ? unsigned{r.number} : static_cast<unsigned>(index + 1);
  if (r.block >= s.block_count) {
    error.set(r.where, "rule %u: rule block %u does not exist", n, unsigned{r.block});
    return false;
  }
  if (!finite(r.weight) || r.weight < 0 || r.weight > 1) {
    error.set(r.where, {exact_number(d(r.weight))}, "rule %u: weight # is outside [0, 1]", n);
    return false;
  }
  if (r.token_count == 0 || r.token_count > kMaxRuleTokens) {
    error.set(
        r.where,
        "rule %u: antecedent has %u tokens, outside [1, %zu] (3 x STIFFIS_FUZZY_MAX_ANTECEDENTS)",
        n, unsigned{r.token_count}, kMaxRuleTokens);
    return false;
  }
  int depth = 0;
  std::size_t terms = 0;
  for (std::size_t k = 0; k < r.token_count; ++k) {
    const RuleToken& tok = r.tokens[k];
    switch (tok.kind) {
      case TokenKind::kTerm: {
        if (tok.variable >= s.input_count) {
          error.set(r.where, "rule %u: antecedent %zu names input %u, but there are %u input%s", n,
                    terms + 1, unsigned{tok.variable}, unsigned{s.input_count},
                    s.input_count == 1 ? "" : "s");
          return false;
        }
        const InputVariable& in = s.inputs[tok.variable];
        if (tok.term >= in.term_count) {
          error.set(r.where, "rule %u: input '%.*s' has no term %u (it has %u)", n,
                    int{in.name.length}, in.name.text.data(), unsigned{tok.term},
                    unsigned{in.term_count});
          return false;
        }
        if (static_cast<std::uint8_t>(tok.hedge) > static_cast<std::uint8_t>(Hedge::kVeryVery)) {
          error.set(r.where, "rule %u: unknown hedge on input '%.*s'", n, int{in.name.length},
                    in.name.text.data());
          return false;
        }
        ++terms;
        ++depth;
        break;
      }
      case TokenKind::kAnd:
      case TokenKind::kOr:
        if (depth < 2) {
          error.set(r.where, "rule %u: %s at token %zu has fewer than two operands", n,
                    tok.kind == TokenKind::kAnd ? "AND" : "OR", k + 1);
          return false;
        }
        --depth;
        break;
      case TokenKind::kNot:
        if (depth < 1) {
          error.set(r.where, "rule %u: NOT at token %zu has no operand", n, k + 1);
          return false;
        }
        break;
      default:
        error.set(r.where, "rule %u: unknown antecedent token %zu", n, k + 1);
        return false;
    }
  }
  if (terms > kMaxAntecedentsPerRule) {
    error.set(
        r.where,
        "rule %u: %zu antecedents, above the %zu a rule holds (STIFFIS_FUZZY_MAX_ANTECEDENTS)", n,
        terms, kMaxAntecedentsPerRule);
    return false;
  }
  if (depth != 1) {
    error.set(r.where, "rule %u: antecedent leaves %d values instead of 1 (missing AND/OR)", n,
              depth);
    return false;
  }
  if (r.consequent_count == 0 || r.consequent_count > kMaxOutputs) {
    error.set(r.where, "rule %u: %u conclusions, outside [1, %zu] (STIFFIS_FUZZY_MAX_OUTPUTS)", n,
              unsigned{r.consequent_count}, kMaxOutputs);
    return false;
  }
  for (std::size_t c = 0; c < r.consequent_count; ++c) {
    const Consequent& con = r.consequents[c];
    if (con.variable >= s.output_count) {
      error.set(r.where, "rule %u: conclusion %zu names output %u, but there are %u output%s", n,
                c + 1, unsigned{con.variable}, unsigned{s.output_count},
                s.output_count == 1 ? "" : "s");
      return false;
    }
    const OutputVariable& out = s.outputs[con.variable];
    if (con.term >= out.term_count) {
      error.set(r.where, "rule %u: output '%.*s' has no term %u (it has %u)", n,
                int{out.name.length}, out.name.text.data(), unsigned{con.term},
                unsigned{out.term_count});
      return false;
    }
    if (static_cast<std::uint8_t>(con.hedge) > static_cast<std::uint8_t>(Hedge::kVeryVery)) {
      error.set(r.where, "rule %u: unknown hedge on output '%.*s'", n, int{out.name.length},
                out.name.text.data());
      return false;
    }
    if (out.defuzzifier == Defuzzifier::kWeightedAverage &&
        (con.negated || con.hedge != Hedge::kNone)) {
      error.set(r.where,
                "rule %u: output '%.*s' is a weighted average of singletons, which takes no "
                "hedge or NOT in a conclusion",
                n, int{out.name.length}, out.name.text.data());
      return false;
    }
    for (std::size_t e = 0; e < c; ++e) {
      if (r.consequents[e].variable == con.variable) {
        error.set(r.where, "rule %u: output '%.*s' is concluded twice", n, int{out.name.length},
                  out.name.text.data());
        return false;
      }
    }
  }
  return true;
}

}  // namespace

bool validate(const System& s, Diagnostic& error) {
  if (s.input_count == 0 || s.input_count > kMaxInputs) {
    error.set({}, "system has %u inputs, outside [1, %zu] (STIFFIS_FUZZY_MAX_INPUTS)",
              unsigned{s.input_count}, kMaxInputs);
    return false;
  }
  if (s.output_count == 0 || s.output_count > kMaxOutputs) {
    error.set({}, "system has %u outputs, outside [1, %zu] (STIFFIS_FUZZY_MAX_OUTPUTS)",
              unsigned{s.output_count}, kMaxOutputs);
    return false;
  }
  if (s.block_count == 0 || s.block_count > kMaxRuleBlocks) {
    error.set({}, "system has %u rule blocks, outside [1, kMaxRuleBlocks = %zu]",
              unsigned{s.block_count}, kMaxRuleBlocks);
    return false;
  }
  if (s.rule_count > kMaxRules) {
    error.set({}, "system has %u rules, above kMaxRules = %zu", unsigned{s.rule_count}, kMaxRules);
    return false;
  }
  if (s.point_count > kMaxPoints) {
    error.set({}, "system has %u point-list vertices, above kMaxPoints = %zu",
              unsigned{s.point_count}, kMaxPoints);
    return false;
  }
  for (std::size_t i = 0; i < s.input_count; ++i) {
    if (!check_variable(s, "input", s.inputs[i], error)) return false;
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    if (!check_output(s, s.outputs[o], error)) return false;
  }
  // One namespace for all variables: a rule's `x IS t` must be unambiguous.
  for (std::size_t i = 0; i < std::size_t{s.input_count} + s.output_count; ++i) {
    const Name& a = i < s.input_count ? s.inputs[i].name : s.outputs[i - s.input_count].name;
    const SourceLocation at =
        i < s.input_count ? s.inputs[i].where : s.outputs[i - s.input_count].where;
    for (std::size_t j = 0; j < i; ++j) {
      const Name& b = j < s.input_count ? s.inputs[j].name : s.outputs[j - s.input_count].name;
      if (a.equals(b.view())) {
        error.set(at, "variable '%.*s' is declared twice", int{a.length}, a.text.data());
        return false;
      }
    }
  }
  for (std::size_t b = 0; b < s.block_count; ++b) {
    const RuleBlock& blk = s.blocks[b];
    if (static_cast<std::uint8_t>(blk.and_operator) >
            static_cast<std::uint8_t>(AndOperator::kBoundedDifference) ||
        static_cast<std::uint8_t>(blk.or_operator) >
            static_cast<std::uint8_t>(OrOperator::kBoundedSum) ||
        static_cast<std::uint8_t>(blk.implication) >
            static_cast<std::uint8_t>(Implication::kProduct) ||
        static_cast<std::uint8_t>(blk.aggregation) >
            static_cast<std::uint8_t>(Aggregation::kProbabilisticOr)) {
      error.set(blk.where, "rule block '%.*s' has an unknown operator", int{blk.name.length},
                blk.name.text.data());
      return false;
    }
  }
  for (std::size_t r = 0; r < s.rule_count; ++r) {
    if (!check_rule(s, r, s.rules[r], error)) return false;
  }
  // The aggregated set of an output is one set: every block feeding it must accumulate alike.
  for (std::size_t o = 0; o < s.output_count; ++o) {
    int first_block = -1;
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      const Rule& rule = s.rules[r];
      bool feeds = false;
      for (std::size_t c = 0; c < rule.consequent_count; ++c) {
        feeds = feeds || rule.consequents[c].variable == o;
      }
      if (!feeds) continue;
      if (first_block < 0) {
        first_block = rule.block;
      } else if (s.blocks[rule.block].aggregation !=
                 s.blocks[static_cast<std::size_t>(first_block)].aggregation) {
        const RuleBlock& blk = s.blocks[rule.block];
        const RuleBlock& first = s.blocks[static_cast<std::size_t>(first_block)];
        error.set(blk.where,
                  "rule blocks '%.*s' and '%.*s' accumulate output '%.*s' with different ACCU "
                  "methods",
                  int{first.name.length}, first.name.text.data(), int{blk.name.length},
                  blk.name.text.data(), int{s.outputs[o].name.length},
                  s.outputs[o].name.text.data());
        return false;
      }
    }
  }
  return true;
}

}  // namespace stiffis::fuzzy
