#pragma once
// Systems built programmatically for the engine tests: the shipped ur5e_stability system
// (issue 2, section 4) and a few of other shapes. Test code: asserts via gtest on misuse.

#include <gtest/gtest.h>

#include <initializer_list>
#include <string_view>
#include <utility>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/system.h>

namespace stiffis::fuzzy::test {

/// Small helper to fill a System without a parser.
class Builder {
 public:
  Builder() { s_.name.assign("test"); }

  int input(std::string_view name, double lo, double hi) {
    InputVariable& v = s_.inputs[s_.input_count];
    v.name.assign(name);
    v.range = {static_cast<Scalar>(lo), static_cast<Scalar>(hi)};
    v.where = {static_cast<std::uint32_t>(10 + s_.input_count), 1};
    return s_.input_count++;
  }
  int output(std::string_view name, double lo, double hi,
             Defuzzifier method = Defuzzifier::kCentroid, std::uint32_t samples = 101,
             SampleWeighting weighting = SampleWeighting::kPoint) {
    OutputVariable& v = s_.outputs[s_.output_count];
    v.name.assign(name);
    v.range = {static_cast<Scalar>(lo), static_cast<Scalar>(hi)};
    v.defuzzifier = method;
    v.sample_count = samples;
    v.weighting = weighting;
    v.where = {static_cast<std::uint32_t>(20 + s_.output_count), 1};
    return s_.output_count++;
  }
  /// Term of input (is_output false) or output variable `var`.
  int term(bool is_output, int var, std::string_view name, MembershipKind kind,
           std::initializer_list<double> params) {
    auto add = [&](auto& v) {
      Term& t = v.terms[v.term_count];
      t.name.assign(name);
      t.mf.kind = kind;
      std::size_t i = 0;
      for (double p : params) t.mf.params[i++] = static_cast<Scalar>(p);
      t.where = {static_cast<std::uint32_t>(30 + v.term_count), 5};
      return v.term_count++;
    };
    return is_output ? add(s_.outputs[static_cast<std::size_t>(var)])
                     : add(s_.inputs[static_cast<std::size_t>(var)]);
  }
  int points(bool is_output, int var, std::string_view name,
             std::initializer_list<std::pair<double, double>> pts) {
    const int t = term(is_output, var, name, MembershipKind::kPointList, {});
    MembershipFunction& mf =
        is_output ? s_.outputs[static_cast<std::size_t>(var)].terms[static_cast<std::size_t>(t)].mf
                  : s_.inputs[static_cast<std::size_t>(var)].terms[static_cast<std::size_t>(t)].mf;
    mf.first_point = s_.point_count;
    for (const auto& p : pts) {
      s_.points[s_.point_count++] = {static_cast<Scalar>(p.first), static_cast<Scalar>(p.second)};
    }
    mf.point_count = static_cast<std::uint16_t>(pts.size());
    return t;
  }
  int block(AndOperator a = AndOperator::kMin, OrOperator o = OrOperator::kMax,
            Implication i = Implication::kMin, Aggregation g = Aggregation::kMax) {
    RuleBlock& b = s_.blocks[s_.block_count];
    b.name.assign(s_.block_count == 0 ? "first" : "second");
    b.and_operator = a;
    b.or_operator = o;
    b.implication = i;
    b.aggregation = g;
    return s_.block_count++;
  }
  /// Starts a rule in block `blk`; then push tokens and conclusions on the returned rule.
  Rule& rule(int blk = 0, double weight = 1) {
    Rule& r = s_.rules[s_.rule_count];
    r.block = static_cast<std::uint8_t>(blk);
    r.weight = static_cast<Scalar>(weight);
    r.number = static_cast<std::uint16_t>(s_.rule_count + 1);
    r.where = {static_cast<std::uint32_t>(100 + s_.rule_count), 3};
    ++s_.rule_count;
    return r;
  }
  static void is(Rule& r, int var, int term, Hedge h = Hedge::kNone) {
    r.tokens[r.token_count++] = {TokenKind::kTerm, static_cast<std::uint8_t>(var),
                                 static_cast<std::uint8_t>(term), h};
  }
  static void op(Rule& r, TokenKind k) { r.tokens[r.token_count++] = {k, 0, 0, Hedge::kNone}; }
  static void then(Rule& r, int out, int term, bool negated = false, Hedge h = Hedge::kNone) {
    r.consequents[r.consequent_count++] = {static_cast<std::uint8_t>(out),
                                           static_cast<std::uint8_t>(term), negated, h};
  }

  System& get() { return s_; }

 private:
  System s_{};
};

/// The shipped ur5e_stability system, issue 2 section 4, built term by term.
inline void build_shipped(System& out) {
  Builder b;
  const int s = b.input("stiffness", 0, 1600);
  const int d = b.input("deformation", 0, 0.06);
  const int p = b.input("damping", 0.027, 0.07);
  struct Spec {
    int var;
    double lo, hi, sigma;
  };
  for (const Spec& v :
       {Spec{s, 0, 1600, 271.78}, Spec{d, 0, 0.06, 0.010192}, Spec{p, 0.027, 0.07, 0.0073042}}) {
    b.term(false, v.var, "low", MembershipKind::kGaussian, {v.lo, v.sigma});
    b.term(false, v.var, "medium", MembershipKind::kGaussian, {(v.lo + v.hi) / 2, v.sigma});
    b.term(false, v.var, "high", MembershipKind::kGaussian, {v.hi, v.sigma});
  }
  const int st = b.output("stability", 0.0361, 32.61);
  b.term(true, st, "less", MembershipKind::kTriangle, {-12.99346, 0.0361, 13.06566});
  b.term(true, st, "moderate", MembershipKind::kTriangle, {3.29349, 16.32305, 29.35261});
  b.term(true, st, "high", MembershipKind::kTriangle, {19.58044, 32.61, 45.63956});
  b.block();
  // 27 rules, S outer, D middle, P inner; L = less (0), M = moderate (1), H = high (2).
  constexpr std::string_view kConsequents =
      "HMLHLLLLL"
      "HMMHMMLLL"
      "HHMHMMMLL";
  for (int i = 0; i < 27; ++i) {
    Rule& r = b.rule();
    Builder::is(r, s, i / 9);
    Builder::is(r, d, (i / 3) % 3);
    Builder::op(r, TokenKind::kAnd);
    Builder::is(r, p, i % 3);
    Builder::op(r, TokenKind::kAnd);
    const char c = kConsequents[static_cast<std::size_t>(i)];
    Builder::then(r, st, c == 'L' ? 0 : c == 'M' ? 1 : 2);
  }
  out = b.get();
}

}  // namespace stiffis::fuzzy::test
