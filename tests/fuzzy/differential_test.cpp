// Differential test against fuzzylite 6.0 (Debian libfuzzylite-dev): each System is converted
// term by term and rule by rule into an fl::Engine and both are evaluated over thousands of
// inputs.
//
// Matched semantics: the engine runs with SampleWeighting::kMidpoint and sample_count equal to
// fuzzylite's resolution (cells sampled at their midpoints, fuzzylite's Centroid, Bisector,
// MeanOfMaximum, SmallestOfMaximum, LargestOfMaximum), and fuzzylite's macheps is set to 0 so
// its comparisons (rule triggering `degree > 0`, plateau detection, the bisector sweep) are
// exact like ours instead of snapping at 1e-6. Inputs are drawn inside the ranges (fuzzylite does
// not clamp). Consequents carry no hedges (fuzzylite hedges the activation degree, MATLAB and we
// hedge the membership function) and NOT is applied to single terms only (fuzzylite's grammar).
//
// Tolerance: 1e-12 x the output range. Both sides evaluate the same formulas on bitwise equal
// sample abscissae; the differences are rounding only (we sum the samples in 16 lanes, fuzzylite
// sequentially; products of memberships associate differently), which is bounded by about
// N x 2^-52 x |range| ~ 2e-14 x range for N = 100.

#include <fl/Headers.h>
#include <gtest/gtest.h>
#include <stiffis/fuzzy/engine.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fuzzy/src/workspace_access.h"
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

using test::Builder;

std::string name_of(const Name& n) {
  return std::string(n.view());
}

fl::Term* to_fl(const System& s, const Term& t) {
  const auto& p = t.mf.params;
  const std::string n = name_of(t.name);
  switch (t.mf.kind) {
    case MembershipKind::kTriangle:
      return new fl::Triangle(n, p[0], p[1], p[2]);
    case MembershipKind::kTrapezoid:
      return new fl::Trapezoid(n, p[0], p[1], p[2], p[3]);
    case MembershipKind::kGaussian:
      return new fl::Gaussian(n, p[0], p[1]);
    case MembershipKind::kGaussian2:
      return new fl::GaussianProduct(n, p[0], p[1], p[2], p[3]);
    case MembershipKind::kBell:
      return new fl::Bell(n, p[2], p[0], p[1]);
    case MembershipKind::kSigmoid:
      return new fl::Sigmoid(n, p[1], p[0]);
    case MembershipKind::kSingleton:
      return new fl::Constant(n, p[0]);
    case MembershipKind::kPointList: {
      std::vector<fl::Discrete::Pair> xy;
      for (std::size_t i = 0; i < t.mf.point_count; ++i) {
        const Point& pt = s.points[t.mf.first_point + i];
        xy.emplace_back(pt.x, pt.y);
      }
      return new fl::Discrete(n, xy);
    }
  }
  return nullptr;
}

fl::TNorm* to_fl(AndOperator op) {
  switch (op) {
    case AndOperator::kMin:
      return new fl::Minimum;
    case AndOperator::kProduct:
      return new fl::AlgebraicProduct;
    case AndOperator::kBoundedDifference:
      return new fl::BoundedDifference;
  }
  return nullptr;
}
fl::SNorm* to_fl(OrOperator op) {
  switch (op) {
    case OrOperator::kMax:
      return new fl::Maximum;
    case OrOperator::kProbabilisticOr:
      return new fl::AlgebraicSum;
    case OrOperator::kBoundedSum:
      return new fl::BoundedSum;
  }
  return nullptr;
}
fl::SNorm* to_fl(Aggregation op) {
  switch (op) {
    case Aggregation::kMax:
      return new fl::Maximum;
    case Aggregation::kBoundedSum:
      return new fl::BoundedSum;
    // Our normalized sum accumulates the plain sum (its normalisation cancels in every
    // defuzzifier); fuzzylite's NormalizedSum is in fact min(1, a + b), so compare UnboundedSum.
    case Aggregation::kNormalizedSum:
      return new fl::UnboundedSum;
    case Aggregation::kProbabilisticOr:
      return new fl::AlgebraicSum;
  }
  return nullptr;
}

fl::Defuzzifier* to_fl(const OutputVariable& o) {
  const int n = static_cast<int>(o.sample_count);
  switch (o.defuzzifier) {
    case Defuzzifier::kCentroid:
      return new fl::Centroid(n);
    case Defuzzifier::kBisector:
      return new fl::Bisector(n);
    case Defuzzifier::kMeanOfMaximum:
      return new fl::MeanOfMaximum(n);
    case Defuzzifier::kSmallestOfMaximum:
      return new fl::SmallestOfMaximum(n);
    case Defuzzifier::kLargestOfMaximum:
      return new fl::LargestOfMaximum(n);
    case Defuzzifier::kWeightedAverage:
      return new fl::WeightedAverage(fl::WeightedDefuzzifier::TakagiSugeno);
    case Defuzzifier::kCentroidExact:
      break;
  }
  return nullptr;
}

const char* hedge_word(Hedge h) {
  switch (h) {
    case Hedge::kNone:
      return "";
    case Hedge::kSomewhat:
      return "somewhat ";
    case Hedge::kVery:
      return "very ";
    default:
      return nullptr;  // fuzzylite's "extremely" is not a power
  }
}

std::string rule_text(const System& s, const Rule& r) {
  std::vector<std::string> stack;
  for (std::size_t k = 0; k < r.token_count; ++k) {
    const RuleToken& t = r.tokens[k];
    switch (t.kind) {
      case TokenKind::kTerm:
        stack.push_back(name_of(s.inputs[t.variable].name) + " is " + hedge_word(t.hedge) +
                        name_of(s.inputs[t.variable].terms[t.term].name));
        break;
      case TokenKind::kNot: {
        // fuzzylite negates terms only: "x is not t".
        const std::size_t at = stack.back().find(" is ");
        EXPECT_NE(at, std::string::npos) << "NOT of a compound antecedent";
        stack.back().insert(at + 4, "not ");
        break;
      }
      case TokenKind::kAnd:
      case TokenKind::kOr: {
        const std::string b = stack.back();
        stack.pop_back();
        const std::string a = stack.back();
        stack.pop_back();
        stack.push_back("(" + a + (t.kind == TokenKind::kAnd ? " and " : " or ") + b + ")");
        break;
      }
    }
  }
  if (stack.empty()) {
    ADD_FAILURE() << "rule without an antecedent";
    return {};
  }
  std::string text = "if " + stack.back() + " then ";
  for (std::size_t c = 0; c < r.consequent_count; ++c) {
    const Consequent& con = r.consequents[c];
    if (c > 0) text += " and ";
    text += name_of(s.outputs[con.variable].name) + " is " +
            name_of(s.outputs[con.variable].terms[con.term].name);
  }
  char weight[64];
  std::snprintf(weight, sizeof weight, " with %.17g", r.weight);
  return text + weight;
}

std::unique_ptr<fl::Engine> to_fl(const System& s) {
  auto engine = std::make_unique<fl::Engine>(name_of(s.name));
  for (std::size_t i = 0; i < s.input_count; ++i) {
    const InputVariable& v = s.inputs[i];
    auto* in = new fl::InputVariable(name_of(v.name), v.range.min, v.range.max);
    for (std::size_t t = 0; t < v.term_count; ++t) in->addTerm(to_fl(s, v.terms[t]));
    engine->addInputVariable(in);
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    const OutputVariable& v = s.outputs[o];
    auto* out = new fl::OutputVariable(name_of(v.name), v.range.min, v.range.max);
    for (std::size_t t = 0; t < v.term_count; ++t) out->addTerm(to_fl(s, v.terms[t]));
    out->setDefuzzifier(to_fl(v));
    // The aggregation of the first block that concludes this output (validate() made them agree).
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      const Rule& rule = s.rules[r];
      for (std::size_t c = 0; c < rule.consequent_count; ++c) {
        if (rule.consequents[c].variable == o && out->getAggregation() == nullptr &&
            v.defuzzifier != Defuzzifier::kWeightedAverage) {
          out->setAggregation(to_fl(s.blocks[rule.block].aggregation));
        }
      }
    }
    EXPECT_EQ(v.default_policy, DefaultPolicy::kValue);
    out->setDefaultValue(v.default_value);
    out->setLockPreviousValue(false);
    engine->addOutputVariable(out);
  }
  for (std::size_t b = 0; b < s.block_count; ++b) {
    const RuleBlock& blk = s.blocks[b];
    auto* block = new fl::RuleBlock(name_of(blk.name));
    block->setConjunction(to_fl(blk.and_operator));
    block->setDisjunction(to_fl(blk.or_operator));
    block->setImplication(blk.implication == Implication::kMin
                              ? static_cast<fl::TNorm*>(new fl::Minimum)
                              : static_cast<fl::TNorm*>(new fl::AlgebraicProduct));
    block->setActivation(new fl::General);
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      if (s.rules[r].block == b)
        block->addRule(fl::Rule::parse(rule_text(s, s.rules[r]), engine.get()));
    }
    engine->addRuleBlock(block);
  }
  std::string status;
  EXPECT_TRUE(engine->isReady(&status)) << status;
  return engine;
}

struct Stats {
  double worst = 0;  // worst |diff| / range
  int equal = 0;     // bitwise equal results
  int defaults = 0;  // no rule fired
  int total = 0;
};

Stats compare(const System& s, int count, std::uint64_t seed) {
  Diagnostic error;
  EXPECT_TRUE(validate(s, error)) << error.message();
  fl::fuzzylite::setMachEps(0.0);  // readme-tests: engine 0
  auto engine = to_fl(s);
  Workspace ws;
  reset(s, ws);
  std::mt19937_64 rng(seed);
  Stats stats;
  std::array<Scalar, kMaxInputs> x{};
  std::array<Scalar, kMaxOutputs> y{};
  for (int k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < s.input_count; ++i) {
      const Range& r = s.inputs[i].range;
      // Mostly uniform, sometimes exactly on a range end.
      const int pick = static_cast<int>(rng() % 20);
      x[i] = pick == 0   ? r.min
             : pick == 1 ? r.max
                         : std::uniform_real_distribution<double>(r.min, r.max)(rng);
      engine->getInputVariable(i)->setValue(x[i]);
    }
    engine->process();
    EXPECT_EQ(evaluate(s, ws, std::span<const Scalar>(x.data(), s.input_count),
                       std::span<Scalar>(y.data(), s.output_count)),
              EvalStatus::kOk);
    for (std::size_t o = 0; o < s.output_count; ++o) {
      const double theirs = engine->getOutputVariable(o)->getValue();
      const double range = s.outputs[o].range.max - s.outputs[o].range.min;
      const double diff = std::abs(y[o] - theirs) / range;
      ++stats.total;
      stats.equal += y[o] == theirs ? 1 : 0;
      stats.defaults += (ws.report().output_flags[o] & kOutputNoRuleFired) != 0 ? 1 : 0;
      stats.worst = std::max(stats.worst, diff);
      if (!(diff <= 1e-12)) {  // readme-tests: engine 1e-12
        ADD_FAILURE() << "output " << o << " at k=" << k << ": ours " << y[o] << " fuzzylite "
                      << theirs << " (x0=" << x[0] << ", x1=" << x[1] << ")";
        return stats;
      }
    }
  }
  std::printf("%-28s %5d outputs: worst |diff|/range = %.3g, bitwise equal %d, no rule fired %d\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(), stats.total,
              stats.worst, stats.equal, stats.defaults);
  return stats;
}

// readme-tests: engine 100
void use_fuzzylite_sampling(System& s, std::uint32_t resolution = 100) {
  for (std::size_t o = 0; o < s.output_count; ++o) {
    s.outputs[o].weighting = SampleWeighting::kMidpoint;
    s.outputs[o].sample_count = resolution;
    s.outputs[o].default_policy = DefaultPolicy::kValue;
    s.outputs[o].default_value = -1;
  }
}

TEST(Differential, ShippedSystemCentroid) {
  System s;
  test::build_shipped(s);
  use_fuzzylite_sampling(s);
  compare(s, 5000, 1);  // readme-tests: engine 5,000 count:systems
}

// Two inputs with every input shape; output terms of four shapes.
void mixed_shapes(Builder& b, Defuzzifier method) {
  const int x = b.input("x", 0, 10);
  b.term(false, x, "low", MembershipKind::kTrapezoid, {0, 0, 3, 5});
  b.term(false, x, "mid", MembershipKind::kBell, {2, 2, 5});
  b.term(false, x, "high", MembershipKind::kSigmoid, {1.5, 7});
  b.term(false, x, "peak", MembershipKind::kTriangle, {2, 6, 9});
  const int y = b.input("y", -1, 1);
  b.term(false, y, "neg", MembershipKind::kGaussian2, {-0.5, 0.3, -0.2, 0.2});
  b.points(false, y, "zero", {{-1, 0}, {0, 1}, {0.5, 0.6}, {1, 0}});
  b.term(false, y, "pos", MembershipKind::kTriangle, {0.2, 1, 1.8});
  b.term(false, y, "wide", MembershipKind::kGaussian, {0.1, 0.6});
  const int z = b.output("z", 0, 100, method);
  b.term(true, z, "small", MembershipKind::kTrapezoid, {0, 10, 20, 40});
  b.term(true, z, "medium", MembershipKind::kGaussian, {50, 10});
  b.term(true, z, "large", MembershipKind::kBell, {15, 3, 80});
  b.points(true, z, "odd", {{60, 0}, {80, 1}, {100, 0.5}});
  b.term(true, z, "two", MembershipKind::kGaussian2, {30, 5, 40, 8});
}

void mixed_rules(Builder& b) {
  {  // x low and y neg -> small
    Rule& r = b.rule();
    Builder::is(r, 0, 0);
    Builder::is(r, 1, 0);
    Builder::op(r, TokenKind::kAnd);
    Builder::then(r, 0, 0);
  }
  {  // x mid or y zero -> medium, weight 0.8
    Rule& r = b.rule(0, 0.8);
    Builder::is(r, 0, 1);
    Builder::is(r, 1, 1);
    Builder::op(r, TokenKind::kOr);
    Builder::then(r, 0, 1);
  }
  {  // x very high and y is not neg -> large
    Rule& r = b.rule();
    Builder::is(r, 0, 2, Hedge::kVery);
    Builder::is(r, 1, 0);
    Builder::op(r, TokenKind::kNot);
    Builder::op(r, TokenKind::kAnd);
    Builder::then(r, 0, 2);
  }
  {  // (x somewhat peak or y pos) and y wide -> odd, weight 0.6
    Rule& r = b.rule(0, 0.6);
    Builder::is(r, 0, 3, Hedge::kSomewhat);
    Builder::is(r, 1, 2);
    Builder::op(r, TokenKind::kOr);
    Builder::is(r, 1, 3);
    Builder::op(r, TokenKind::kAnd);
    Builder::then(r, 0, 3);
  }
  {  // x is not low -> two
    Rule& r = b.rule(0, 0.9);
    Builder::is(r, 0, 0);
    Builder::op(r, TokenKind::kNot);
    Builder::then(r, 0, 4);
  }
  {  // y zero -> medium (a second rule on the same term)
    Rule& r = b.rule(0, 0.5);
    Builder::is(r, 1, 1);
    Builder::then(r, 0, 1);
  }
}

TEST(Differential, ProductProborBoundedSumCentroid) {
  Builder b;
  mixed_shapes(b, Defuzzifier::kCentroid);
  b.block(AndOperator::kProduct, OrOperator::kProbabilisticOr, Implication::kProduct,
          Aggregation::kBoundedSum);
  mixed_rules(b);
  use_fuzzylite_sampling(b.get(), 200);
  compare(b.get(), 5000, 2);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, BoundedOperatorsNormalizedSumBisector) {
  Builder b;
  mixed_shapes(b, Defuzzifier::kBisector);
  b.block(AndOperator::kBoundedDifference, OrOperator::kBoundedSum, Implication::kMin,
          Aggregation::kNormalizedSum);
  mixed_rules(b);
  use_fuzzylite_sampling(b.get(), 100);
  compare(b.get(), 5000, 3);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, ProbabilisticOrAggregationCentroidTwoBlocks) {
  Builder b;
  mixed_shapes(b, Defuzzifier::kCentroid);
  b.block(AndOperator::kMin, OrOperator::kMax, Implication::kMin, Aggregation::kProbabilisticOr);
  b.block(AndOperator::kProduct, OrOperator::kProbabilisticOr, Implication::kProduct,
          Aggregation::kProbabilisticOr);
  mixed_rules(b);
  System& s = b.get();
  for (std::size_t r = 3; r < s.rule_count; ++r) s.rules[r].block = 1;
  use_fuzzylite_sampling(s, 150);
  compare(s, 5000, 4);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, SmallestAndLargestOfMaximumTwoOutputs) {
  Builder b;
  mixed_shapes(b, Defuzzifier::kSmallestOfMaximum);
  const int w = b.output("w", -5, 5, Defuzzifier::kLargestOfMaximum);
  b.term(true, w, "left", MembershipKind::kTriangle, {-5, -3, 0});
  b.term(true, w, "right", MembershipKind::kTrapezoid, {-1, 1, 3, 5});
  b.block(AndOperator::kMin, OrOperator::kMax, Implication::kMin, Aggregation::kMax);
  mixed_rules(b);
  System& s = b.get();
  // Second conclusions on w.
  for (std::size_t r = 0; r < s.rule_count; ++r)
    Builder::then(s.rules[r], w, static_cast<int>(r % 2));
  use_fuzzylite_sampling(s, 100);
  compare(s, 5000, 5);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, MeanOfMaximumProductImplication) {
  Builder b;
  mixed_shapes(b, Defuzzifier::kMeanOfMaximum);
  b.block(AndOperator::kMin, OrOperator::kMax, Implication::kProduct, Aggregation::kMax);
  mixed_rules(b);
  use_fuzzylite_sampling(b.get(), 300);
  compare(b.get(), 5000, 6);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, WeightedAverageOfSingletons) {
  Builder b;
  const int x = b.input("x", 0, 10);
  b.term(false, x, "low", MembershipKind::kTrapezoid, {0, 0, 3, 5});
  b.term(false, x, "mid", MembershipKind::kBell, {2, 2, 5});
  b.term(false, x, "high", MembershipKind::kSigmoid, {1.5, 7});
  const int y = b.input("y", -1, 1);
  b.term(false, y, "neg", MembershipKind::kGaussian2, {-0.5, 0.3, -0.2, 0.2});
  b.points(false, y, "zero", {{-1, 0}, {0, 1}, {0.5, 0.6}, {1, 0}});
  const int z = b.output("z", 0, 100, Defuzzifier::kWeightedAverage);
  b.term(true, z, "a", MembershipKind::kSingleton, {12});
  b.term(true, z, "b", MembershipKind::kSingleton, {55});
  b.term(true, z, "c", MembershipKind::kSingleton, {91});
  const int w = b.output("w", -1, 1, Defuzzifier::kWeightedAverage);
  b.term(true, w, "n", MembershipKind::kSingleton, {-0.75});
  b.term(true, w, "p", MembershipKind::kSingleton, {0.5});
  b.block(AndOperator::kProduct, OrOperator::kProbabilisticOr);
  b.block(AndOperator::kMin, OrOperator::kMax);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) {
      Rule& r = b.rule((i + j) % 2, 0.5 + 0.25 * j);
      Builder::is(r, x, i);
      Builder::is(r, y, j);
      Builder::op(r, (i + j) % 2 == 0 ? TokenKind::kAnd : TokenKind::kOr);
      Builder::then(r, z, (i + j) % 3);
      if (i != 1) Builder::then(r, w, (i * j) % 2);
    }
  }
  use_fuzzylite_sampling(b.get());
  compare(b.get(), 5000, 7);  // readme-tests: engine 5,000 count:systems
}

TEST(Differential, GapsWhereNoRuleFiresGiveTheDefault) {
  // Input terms with gaps between them: in the gaps no rule fires and both return DEFAULT.
  Builder b;
  const int x = b.input("x", 0, 10);
  b.term(false, x, "a", MembershipKind::kTriangle, {1, 2, 3});
  b.term(false, x, "b", MembershipKind::kTrapezoid, {4, 5, 6, 7});
  const int y = b.input("y", 0, 1);
  b.term(false, y, "c", MembershipKind::kTriangle, {0, 0.3, 0.6});
  const int z = b.output("z", 0, 10, Defuzzifier::kCentroid);
  b.term(true, z, "lo", MembershipKind::kTriangle, {0, 2, 5});
  b.term(true, z, "hi", MembershipKind::kTrapezoid, {4, 6, 8, 10});
  b.block();
  Rule& r1 = b.rule();
  Builder::is(r1, x, 0);
  Builder::is(r1, y, 0);
  Builder::op(r1, TokenKind::kAnd);
  Builder::then(r1, z, 0);
  Rule& r2 = b.rule();
  Builder::is(r2, x, 1);
  Builder::then(r2, z, 1);
  use_fuzzylite_sampling(b.get());
  const Stats stats = compare(b.get(), 5000, 8);  // readme-tests: engine 5,000 count:systems
  EXPECT_GT(stats.defaults, 500);
}

// The exact centroid (the prepared table) against fuzzylite's Centroid at resolution 40,000 on
// the shipped system. Tolerance 1e-8 x range: the midpoint rule integrates a linear piece
// exactly and errs only in the cells holding one of the set's few kinks, by O(h^2) each with
// h = 32.6 / 40,000 = 8e-4 (about 5e-10 of the range measured); the exact side is exact to
// rounding (see closed_form_test).
TEST(Differential, ShippedSystemExactCentroidAgainstFineSampling) {
  System s;
  test::build_shipped(s);
  // fuzzylite's resolution is beyond our sampled capacity: build its engine, then ours exact.
  use_fuzzylite_sampling(s, 40000);
  fl::fuzzylite::setMachEps(0.0);
  auto engine = to_fl(s);
  s.outputs[0].defuzzifier = Defuzzifier::kCentroidExact;
  s.outputs[0].sample_count = 101;
  Diagnostic error;
  ASSERT_TRUE(validate(s, error)) << error.message();
  Workspace ws;
  reset(s, ws);
  ASSERT_NE(detail::WorkspaceAccess::plan(ws).exact_groups[0], 0u)
      << "the shipped output should get an exact-centroid table";
  std::mt19937_64 rng(9);
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    std::array<Scalar, 3> x{};
    for (std::size_t i = 0; i < 3; ++i) {
      const Range& r = s.inputs[i].range;
      x[i] = std::uniform_real_distribution<double>(r.min, r.max)(rng);
      engine->getInputVariable(i)->setValue(x[i]);
    }
    engine->process();
    std::array<Scalar, 1> y{};
    ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
    const double diff = std::abs(y[0] - engine->getOutputVariable(0)->getValue()) / 32.5739;
    worst = std::max(worst, diff);
    EXPECT_LE(diff, 1e-8) << "input " << k;
  }
  std::printf("exact centroid vs fuzzylite at 40,000 points: worst |diff|/range = %.3g\n", worst);
}

}  // namespace
}  // namespace stiffis::fuzzy
