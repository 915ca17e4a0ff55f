// evaluate(): the shipped system against a naive MATLAB-style reference, every defuzzifier on
// hand-computed cases, evalfis semantics (clamping, NaN, defaults), zero heap, sizes, and the
// exact centroid's convergence.

#include <gtest/gtest.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "allocation_counter.h"
#include "fuzzy/src/aggregate.h"
#include "fuzzy/src/breakpoints.h"
#include "fuzzy/src/workspace_access.h"
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

using test::Builder;

// Evaluate once with a fresh workspace; fails the test on a non-kOk status.
Scalar eval1(const System& s, std::initializer_list<Scalar> in, Workspace* ws_out = nullptr) {
  static Workspace ws;
  Workspace& ws_ref = ws_out != nullptr ? *ws_out : ws;
  reset(s, ws_ref);
  std::array<Scalar, kMaxOutputs> out{};
  const std::array<Scalar, 3> tmp{};
  (void)tmp;
  std::array<Scalar, kMaxInputs> x{};
  std::size_t n = 0;
  for (Scalar v : in) x[n++] = v;
  EXPECT_EQ(evaluate(s, ws_ref, std::span<const Scalar>(x.data(), n),
                     std::span<Scalar>(out.data(), s.output_count)),
            EvalStatus::kOk);
  return out[0];
}

// MATLAB evalfis written the slow, obvious way: 27 rules x 101 points, no shortcuts.
double reference_shipped(const System& s, const std::array<double, 3>& x) {
  const OutputVariable& out = s.outputs[0];
  const std::size_t n = out.sample_count;
  const double lo = out.range.min, hi = out.range.max;
  double num = 0, den = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double z = lo + static_cast<double>(i) * ((hi - lo) / static_cast<double>(n - 1));
    double mu = 0;
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      const Rule& rule = s.rules[r];
      double w = 1;
      for (std::size_t k = 0; k < rule.token_count; ++k) {
        const RuleToken& t = rule.tokens[k];
        if (t.kind != TokenKind::kTerm) continue;
        const double xi = std::clamp(x[t.variable], s.inputs[t.variable].range.min,
                                     s.inputs[t.variable].range.max);
        w = std::min(w, membership(s, s.inputs[t.variable].terms[t.term].mf, xi));
      }
      const double m = membership(s, out.terms[rule.consequents[0].term].mf, z);
      mu = std::max(mu, std::min(w, m));
    }
    num += z * mu;
    den += mu;
  }
  return num / den;
}

TEST(Engine, ShippedSystemValidatesAndMatchesTheNaiveReference) {
  System s;
  test::build_shipped(s);
  Diagnostic error;
  ASSERT_TRUE(validate(s, error)) << error.message();
  Workspace ws;
  reset(s, ws);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> us(0, 1600), ud(0, 0.06), up(0.027, 0.07);
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    const std::array<double, 3> x{us(rng), ud(rng), up(rng)};
    std::array<double, 1> y{};
    ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
    const double ref = reference_shipped(s, x);
    worst = std::max(worst, std::abs(y[0] - ref));
    // Same formula, summed in 16 lanes instead of one: a few ulps of the range.
    ASSERT_NEAR(y[0], ref, 1e-12) << x[0] << " " << x[1] << " " << x[2];
    EXPECT_EQ(ws.report().output_flags[0], 0);
  }
  std::printf("shipped vs naive reference: worst |diff| = %.3g\n", worst);
}

TEST(Engine, ShippedSystemAtTheCentreIsModerate) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  // Every input at its medium centre: a medium term is 1 there, a low or high term is
  // exp(-k^2 / 2) with k = half range / sigma (about 2.94 for all three inputs, so 0.0131).
  const Scalar y = eval1(s, {800, 0.03, 0.0485}, &ws);
  const std::array<double, 3> off{std::exp(-0.5 * std::pow(800.0 / 271.78, 2)),
                                  std::exp(-0.5 * std::pow(0.03 / 0.010192, 2)),
                                  std::exp(-0.5 * std::pow((0.0485 - 0.027) / 0.0073042, 2))};
  // Rule i has stiffness term i / 9, deformation (i / 3) % 3, damping i % 3 (1 = medium).
  std::array<double, 3> height{};  // per output term: the largest strength of its rules
  for (std::size_t i = 0; i < 27; ++i) {
    const std::array<std::size_t, 3> term{i / 9, (i / 3) % 3, i % 3};
    double expected = 1;
    for (std::size_t v = 0; v < 3; ++v)
      if (term[v] != 1) expected = std::min(expected, off[v]);
    // exp() and the engine's Gaussian differ in rounding only: a few ulps of 1.
    EXPECT_NEAR(ws.report().rule_strength[i], expected, 4e-16) << "rule " << i + 1;
    const std::size_t t = s.rules[i].consequents[0].term;
    height[t] = std::max(height[t], expected);
  }
  // Rule MMM clips "moderate" at 1; "less" and "high" are clipped one off-centre input away
  // (LMM/MHM less, MML high), at nearly the same height. The grid (101 points) and "moderate"
  // are symmetric about the range's midpoint c, so with equal heights the centroid would be c;
  // replacing h_high by h_less changes each mu_i by at most |h_high - h_less|, which bounds the
  // shift: |y - c| <= |h_high - h_less| sum_i |z_i - c| / sum_i mu_i, with sum mu at least
  // that of "moderate" alone.
  EXPECT_EQ(height[1], 1.0);
  const double h_less = height[0];
  const double h_high = height[2];
  const OutputVariable& out = s.outputs[0];
  const double lo = out.range.min, hi = out.range.max, c = (lo + hi) / 2;
  double arm = 0, mass = 0;
  for (std::size_t i = 0; i < 101; ++i) {
    const double z = lo + static_cast<double>(i) * (hi - lo) / 100;
    arm += std::abs(z - c);
    mass += membership(s, out.terms[1].mf, z);
  }
  const double bound = std::abs(h_high - h_less) * arm / mass;
  std::printf("centre: y - midpoint = %.3g, bound %.3g\n", y - c, bound);
  EXPECT_NEAR(c, 16.32305, 1e-12);
  EXPECT_LE(std::abs(y - c), bound + 1e-12);
  EXPECT_NEAR(y, reference_shipped(s, {800, 0.03, 0.0485}), 1e-12);
  EXPECT_EQ(dominant_term(s.outputs[0], s, y), 1);
  // Strong, stiff, lightly damped, little deformation: high stability.
  const Scalar high = eval1(s, {1600, 0, 0.027}, &ws);
  EXPECT_EQ(dominant_term(s.outputs[0], s, high), 2);
  const Scalar low = eval1(s, {0, 0.06, 0.07}, &ws);
  EXPECT_EQ(dominant_term(s.outputs[0], s, low), 0);
}

TEST(Engine, RuleStrengthsAreTheMinOfTheMemberships) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  (void)eval1(s, {400, 0.015, 0.04}, &ws);
  const double ms = membership(s, s.inputs[0].terms[1].mf, 400);            // stiffness medium
  const double dl = membership(s, s.inputs[1].terms[0].mf, 0.015);          // deformation low
  const double ph = membership(s, s.inputs[2].terms[2].mf, 0.04);           // damping high
  EXPECT_EQ(ws.report().rule_strength[9 + 0 + 2], std::min({ms, dl, ph}));  // rule MLH
}

// One input x in [0, 1] with a ramp; one output z in [0, 10] with the triangle (0, 0, 10).
System ramp_system(Defuzzifier method, std::uint32_t samples, SampleWeighting weighting,
                   Implication implication = Implication::kMin) {
  Builder b;
  const int x = b.input("x", 0, 1);
  b.term(false, x, "up", MembershipKind::kTriangle, {0, 1, 1});
  const int z = b.output("z", 0, 10, method, samples, weighting);
  b.term(true, z, "fall", MembershipKind::kTriangle, {0, 0, 10});
  b.block(AndOperator::kMin, OrOperator::kMax, implication);
  Rule& r = b.rule();
  Builder::is(r, x, 0);
  Builder::then(r, z, 0);
  return b.get();
}

TEST(Defuzzify, CentroidOfAFallingRampByHand) {
  // mu_i = 1 - i/10 on x_i = 0..10: sum mu = 5.5, sum x mu = 16.5.
  EXPECT_DOUBLE_EQ(eval1(ramp_system(Defuzzifier::kCentroid, 11, SampleWeighting::kPoint), {1}),
                   3.0);
  // Trapezoid weights: area 5.0, moment 16.5 (Octave's trapz).
  EXPECT_DOUBLE_EQ(eval1(ramp_system(Defuzzifier::kCentroid, 11, SampleWeighting::kTrapezoid), {1}),
                   3.3);
  // fuzzylite: 10 cells sampled at 0.5 .. 9.5: sum mu = 5, sum x mu = 16.75.
  EXPECT_DOUBLE_EQ(eval1(ramp_system(Defuzzifier::kCentroid, 10, SampleWeighting::kMidpoint), {1}),
                   3.35);
  // Exact: the centroid of a right triangle is a third of the way from the right angle.
  EXPECT_NEAR(eval1(ramp_system(Defuzzifier::kCentroidExact, 11, SampleWeighting::kPoint), {1}),
              10.0 / 3.0, 1e-14);
}

TEST(Defuzzify, ExactCentroidOfAClippedRamp) {
  // Clipped at h = 0.5: mu = 0.5 on [0, 5], 1 - z/10 on [5, 10].
  // area = 2.5 + 1.25 = 3.75; moment = 6.25 + (integral 5..10 of z - z^2/10 = 37.5 - 29.1667).
  const double moment = 6.25 + (37.5 - (1000.0 - 125.0) / 30.0);
  EXPECT_NEAR(eval1(ramp_system(Defuzzifier::kCentroidExact, 11, SampleWeighting::kPoint), {0.5}),
              moment / 3.75, 1e-14);
  // Product implication scales: the centroid of the scaled triangle is unchanged.
  EXPECT_NEAR(eval1(ramp_system(Defuzzifier::kCentroidExact, 11, SampleWeighting::kPoint,
                                Implication::kProduct),
                    {0.5}),
              10.0 / 3.0, 1e-14);
}

TEST(Defuzzify, BisectorByHand) {
  // Cumulative mu: 1, 1.9, 2.7, 3.4 reaches half of 5.5 at x = 3.
  EXPECT_DOUBLE_EQ(eval1(ramp_system(Defuzzifier::kBisector, 11, SampleWeighting::kPoint), {1}),
                   3.0);
  // Cumulative trapezoids 0.95, 1.8, 2.55 reach half of 5.0 at x = 3.
  EXPECT_DOUBLE_EQ(eval1(ramp_system(Defuzzifier::kBisector, 11, SampleWeighting::kTrapezoid), {1}),
                   3.0);
  // fuzzylite's sweep on 10 cells: left takes 0.5, 1.5, 2.5 (0.95+0.85+0.75 = 2.55), right
  // takes 9.5 .. 3.5 (0.05 + ... + 0.65 = 2.45); result (2.55 * 3.5 + 2.45 * 2.5) / 5.
  EXPECT_NEAR(eval1(ramp_system(Defuzzifier::kBisector, 10, SampleWeighting::kMidpoint), {1}),
              (2.55 * 3.5 + 2.45 * 2.5) / 5.0, 1e-14);
}

TEST(Defuzzify, MaximumMethodsByHand) {
  // Clipped at 0.5: plateau on x = 0..5 of the 11 points.
  EXPECT_DOUBLE_EQ(
      eval1(ramp_system(Defuzzifier::kMeanOfMaximum, 11, SampleWeighting::kPoint), {0.5}), 2.5);
  EXPECT_DOUBLE_EQ(
      eval1(ramp_system(Defuzzifier::kSmallestOfMaximum, 11, SampleWeighting::kPoint), {0.5}), 0.0);
  EXPECT_DOUBLE_EQ(
      eval1(ramp_system(Defuzzifier::kLargestOfMaximum, 11, SampleWeighting::kPoint), {0.5}), 5.0);
  // Unclipped ramp: the maximum is the single point x = 0 (midpoints: 0.5).
  EXPECT_DOUBLE_EQ(
      eval1(ramp_system(Defuzzifier::kMeanOfMaximum, 11, SampleWeighting::kPoint), {1}), 0.0);
  EXPECT_DOUBLE_EQ(
      eval1(ramp_system(Defuzzifier::kMeanOfMaximum, 10, SampleWeighting::kMidpoint), {1}), 0.5);
}

TEST(Defuzzify, MeanOfMaximumAveragesEveryMaximumButMidpointTakesTheFirstPlateau) {
  // Two separated plateaus of equal height: MATLAB averages all maximal points, fuzzylite the
  // first plateau only.
  Builder b;
  const int x = b.input("x", 0, 1);
  b.term(false, x, "up", MembershipKind::kTriangle, {0, 1, 1});
  const int z = b.output("z", 0, 10, Defuzzifier::kMeanOfMaximum, 11, SampleWeighting::kPoint);
  b.term(true, z, "left", MembershipKind::kTrapezoid, {-1, 0, 2, 3});
  b.term(true, z, "right", MembershipKind::kTrapezoid, {7, 8, 10, 11});
  b.block();
  for (int t = 0; t < 2; ++t) {
    Rule& r = b.rule();
    Builder::is(r, x, 0);
    Builder::then(r, z, t);
  }
  System s = b.get();
  // Points 0, 1, 2 and 8, 9, 10 at 1.
  EXPECT_DOUBLE_EQ(eval1(s, {1}), 5.0);
  s.outputs[0].weighting = SampleWeighting::kMidpoint;
  s.outputs[0].sample_count = 10;  // cells at 0.5 .. 9.5: first plateau 0.5, 1.5
  EXPECT_DOUBLE_EQ(eval1(s, {1}), 1.0);
}

TEST(Defuzzify, WeightedAverageOfSingletonsPerRule) {
  Builder b;
  const int x = b.input("x", 0, 1);
  b.term(false, x, "up", MembershipKind::kTriangle, {0, 1, 1});
  b.term(false, x, "down", MembershipKind::kTriangle, {0, 0, 1});
  const int z = b.output("z", 0, 10, Defuzzifier::kWeightedAverage);
  b.term(true, z, "two", MembershipKind::kSingleton, {2});
  b.term(true, z, "eight", MembershipKind::kSingleton, {8});
  b.block();
  Rule& r1 = b.rule();
  Builder::is(r1, x, 1);
  Builder::then(r1, z, 0);
  Rule& r2 = b.rule(0, 0.5);
  Builder::is(r2, x, 0);
  Builder::then(r2, z, 1);
  // x = 0.75: w1 = 0.25, w2 = 0.5 * 0.75 = 0.375 -> (0.5 + 3) / 0.625.
  Diagnostic e;
  ASSERT_TRUE(validate(b.get(), e)) << e.message();
  EXPECT_DOUBLE_EQ(eval1(b.get(), {0.75}), 3.5 / 0.625);
}

System gap_system(DefaultPolicy policy, Scalar value = 0) {
  Builder b;
  const int x = b.input("x", 0, 10);
  b.term(false, x, "mid", MembershipKind::kTriangle, {4, 5, 6});
  const int z = b.output("z", 0, 10);
  b.term(true, z, "t", MembershipKind::kTriangle, {6, 8, 10});
  b.get().outputs[0].default_policy = policy;
  b.get().outputs[0].default_value = value;
  b.block();
  Rule& r = b.rule();
  Builder::is(r, x, 0);
  Builder::then(r, z, 0);
  return b.get();
}

TEST(Semantics, NoRuleFiredGivesTheDefaultAndFlagsIt) {
  for (auto policy : {DefaultPolicy::kRangeMidpoint, DefaultPolicy::kValue}) {
    const System s = gap_system(policy, 7.5);
    Workspace ws;
    reset(s, ws);
    std::array<Scalar, 1> x{1}, y{-1};
    ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
    EXPECT_EQ(y[0], policy == DefaultPolicy::kValue ? 7.5 : 5.0);
    EXPECT_EQ(ws.report().output_flags[0] & kOutputNoRuleFired, kOutputNoRuleFired);
  }
}

// Issue 9 item 5: a term narrower than the sample step (0..100, 101 points, a triangle 0.6 wide
// between samples) is 0 at every sample although its rule fires at strength 1. That is its own
// flag, for every sampled method and weighting, fast strategy or general; the exact centroid
// finds it.
TEST(Semantics, AFiredRuleWhoseSetMissesEverySampleIsFlaggedZeroAreaNotNoRuleFired) {
  const Defuzzifier sampled[] = {Defuzzifier::kCentroid, Defuzzifier::kBisector,
                                 Defuzzifier::kMeanOfMaximum, Defuzzifier::kSmallestOfMaximum,
                                 Defuzzifier::kLargestOfMaximum};
  for (const Defuzzifier method : sampled) {
    for (const SampleWeighting weighting :
         {SampleWeighting::kPoint, SampleWeighting::kTrapezoid, SampleWeighting::kMidpoint}) {
      for (const bool prepared : {true, false}) {
        Builder b;
        const int x = b.input("x", 0, 1);
        b.term(false, x, "all", MembershipKind::kTrapezoid, {-1, 0, 1, 2});
        const int z = b.output("z", 0, 100, method, 101, weighting);
        // Between the samples 10 and 11, or (midpoint: 101 cells) 10.396 and 11.386.
        const bool midpoint = weighting == SampleWeighting::kMidpoint;
        if (midpoint) {
          b.term(true, z, "lo", MembershipKind::kTriangle, {10.5, 10.8, 11.1});
        } else {
          b.term(true, z, "lo", MembershipKind::kTriangle, {10.2, 10.5, 10.8});
        }
        b.get().outputs[0].default_policy = DefaultPolicy::kValue;
        b.get().outputs[0].default_value = 42;
        b.block();
        Rule& r = b.rule();
        Builder::is(r, x, 0);
        Builder::then(r, z, 0);
        const System& s = b.get();
        Diagnostic e;
        ASSERT_TRUE(validate(s, e)) << e.message();
        Workspace ws;
        if (prepared) {
          reset(s, ws);
        } else {
          detail::reset_reference(s, ws);
        }
        std::array<Scalar, 1> in{0.5}, y{-1};
        ASSERT_EQ(evaluate(s, ws, in, y), EvalStatus::kOk);
        const int m = static_cast<int>(method), w = static_cast<int>(weighting);
        EXPECT_EQ(ws.report().rule_strength[0], 1) << m << " " << w;
        EXPECT_EQ(y[0], 42) << m << " " << w;
        EXPECT_EQ(ws.report().output_flags[0], kOutputZeroArea) << m << " " << w << " " << prepared;
      }
    }
  }
  Builder b;
  const int x = b.input("x", 0, 1);
  b.term(false, x, "all", MembershipKind::kTrapezoid, {-1, 0, 1, 2});
  const int z = b.output("z", 0, 100, Defuzzifier::kCentroidExact);
  b.term(true, z, "lo", MembershipKind::kTriangle, {10.2, 10.5, 10.8});
  b.block();
  Rule& r = b.rule();
  Builder::is(r, x, 0);
  Builder::then(r, z, 0);
  Workspace ws;
  reset(b.get(), ws);
  std::array<Scalar, 1> in{0.5}, y{-1};
  ASSERT_EQ(evaluate(b.get(), ws, in, y), EvalStatus::kOk);
  EXPECT_NEAR(y[0], 10.5, 1e-9);
  EXPECT_EQ(ws.report().output_flags[0], 0);
}

TEST(Semantics, NoChangeKeepsTheLastValue) {
  const System s = gap_system(DefaultPolicy::kKeepLast);
  Workspace ws;
  reset(s, ws);
  std::array<Scalar, 1> x{5}, y{};
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  const Scalar fired = y[0];
  EXPECT_NEAR(fired, 8.0, 1e-12);
  EXPECT_EQ(ws.report().output_flags[0], 0);
  x[0] = 0;
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  EXPECT_EQ(y[0], fired);
  EXPECT_EQ(ws.report().output_flags[0], kOutputNoRuleFired);
  // Right after reset (no value yet) NC reads the midpoint.
  reset(s, ws);
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  EXPECT_EQ(y[0], 5.0);
}

TEST(Semantics, OutOfRangeInputsAreClampedAndFlagged) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  reset(s, ws);
  std::array<Scalar, 3> inside{1600, 0.0, 0.05}, outside{2500, -0.5, 0.05};
  std::array<Scalar, 1> a{}, b{};
  ASSERT_EQ(evaluate(s, ws, inside, a), EvalStatus::kOk);
  EXPECT_EQ(ws.report().output_flags[0], 0);
  ASSERT_EQ(evaluate(s, ws, outside, b), EvalStatus::kOk);
  EXPECT_EQ(a[0], b[0]);
  EXPECT_EQ(ws.report().input_flags[0], kInputClamped);
  EXPECT_EQ(ws.report().input_flags[1], kInputClamped);
  EXPECT_EQ(ws.report().input_flags[2], 0);
  EXPECT_EQ(ws.report().output_flags[0], kOutputInputClamped);
}

TEST(Semantics, NonFiniteInputsAreRefusedAndOutputsUntouched) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  reset(s, ws);
  std::array<Scalar, 3> good{800, 0.03, 0.05};
  std::array<Scalar, 1> y{};
  ASSERT_EQ(evaluate(s, ws, good, y), EvalStatus::kOk);
  const Scalar before = y[0];
  const auto strengths = ws.report().rule_strength;
  for (Scalar bad :
       {std::numeric_limits<Scalar>::quiet_NaN(), std::numeric_limits<Scalar>::infinity(),
        -std::numeric_limits<Scalar>::infinity()}) {
    std::array<Scalar, 3> in{800, bad, 0.05};
    y[0] = before;
    EXPECT_EQ(evaluate(s, ws, in, y), EvalStatus::kInputNotFinite);
    EXPECT_EQ(y[0], before);
    EXPECT_EQ(ws.report().input_flags[1], kInputNotFinite);
    EXPECT_EQ(ws.report().input_flags[0], 0);
    EXPECT_EQ(ws.report().rule_strength, strengths);
  }
}

TEST(Semantics, ArityMismatchIsRefused) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  reset(s, ws);
  std::array<Scalar, 2> two{1, 2};
  std::array<Scalar, 3> three{1, 2, 3};
  std::array<Scalar, 1> y{};
  EXPECT_EQ(evaluate(s, ws, two, y), EvalStatus::kArityMismatch);
  EXPECT_EQ(evaluate(s, ws, three, std::span<Scalar>(y.data(), 0)), EvalStatus::kArityMismatch);
}

// reset() is mandatory: a Workspace never reset, or last reset for another System, is refused
// before anything is read or written, and the same Workspace runs once reset for this System.
TEST(Semantics, EvaluateWithoutResetForThisSystemIsRefused) {
  System s, other;
  test::build_shipped(s);
  test::build_shipped(other);
  std::array<Scalar, 3> x{800, 0.03, 0.05};
  std::array<Scalar, 1> y{-1};
  Workspace ws;
  EXPECT_FALSE(is_reset_for(ws, s));
  EXPECT_EQ(evaluate(s, ws, x, y), EvalStatus::kNotReset);
  EXPECT_EQ(y[0], -1);
  EXPECT_EQ(ws.report().rule_strength[0], 0);
  reset(other, ws);
  EXPECT_FALSE(is_reset_for(ws, s));
  EXPECT_EQ(evaluate(s, ws, x, y), EvalStatus::kNotReset);
  EXPECT_EQ(y[0], -1);
  reset(s, ws);
  EXPECT_TRUE(is_reset_for(ws, s));
  ASSERT_EQ(evaluate(s, ws, x, y), EvalStatus::kOk);
  EXPECT_NE(y[0], -1);
  EXPECT_GT(ws.report().rule_strength[0] + ws.report().rule_strength[13], 0);
}

// The fast strategies reset() picks for the shipped system agree with the general ones (the
// reference plan: RPN rules, the aggregated set evaluated at each sample).
TEST(Semantics, FastStrategiesGiveTheSameResultAsTheGeneralOnes) {
  System s;
  test::build_shipped(s);
  Workspace prepared, cold;
  reset(s, prepared);
  detail::reset_reference(s, cold);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  // readme-tests: fast-strategies 200
  for (int k = 0; k < 200; ++k) {
    std::array<Scalar, 3> x{1600 * u(rng), 0.06 * u(rng), 0.027 + 0.043 * u(rng)};
    std::array<Scalar, 1> a{}, b{};
    ASSERT_EQ(evaluate(s, prepared, x, a), EvalStatus::kOk);
    ASSERT_EQ(evaluate(s, cold, x, b), EvalStatus::kOk);
    // Cached rows sum i mu_i, the on-the-fly path x_i mu_i: equal up to rounding.
    EXPECT_NEAR(a[0], b[0], 1e-13 * 32.6);  // readme-tests: fast-strategies 1e-13
  }
}

// The docs state the footprint three times (docs/performance.md: the memory table
// tests/benchmarks/report writes and the targets table; docs/engine.md: the capacities); each
// must be the real figure, so a capacity change fails here until the docs say what the build is.
std::string readme() {
  std::stringstream text;
  for (const char* page : {"/docs/performance.md", "/docs/engine.md"}) {
    std::ifstream in(std::string(STIFFIS_SOURCE_DIR) + page);
    if (!in) return {};  // a page gone is a failure, not a pass on the other one
    text << in.rdbuf();
  }
  return text.str();
}

// The number (thousands separated by commas allowed) right after the first `marker`, or -1.
long number_after(const std::string& text, const std::string& marker) {
  const std::size_t at = text.find(marker);
  if (at == std::string::npos) return -1;
  std::string digits;
  for (std::size_t i = at + marker.size(); i < text.size(); ++i) {
    if (text[i] >= '0' && text[i] <= '9') {
      digits += text[i];
    } else if (text[i] != ',' || digits.empty()) {
      break;
    }
  }
  return digits.empty() ? -1 : std::stol(digits);
}

TEST(Footprint, ShippedSystemPlusWorkspaceFitIn16KiBAsTheReadmeStates) {
  const long system = static_cast<long>(sizeof(System));
  const long workspace = static_cast<long>(sizeof(Workspace));
  std::printf("sizeof(System) = %ld, sizeof(Workspace) = %ld, total = %ld bytes\n", system,
              workspace, system + workspace);
  EXPECT_LE(system + workspace, 16 * 1024);
  const std::string text = readme();
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(number_after(text, "| fuzzy::System (capacity-sized) | "), system);
  EXPECT_EQ(number_after(text, "| fuzzy::Workspace | "), workspace);
  EXPECT_EQ(number_after(text, "`sizeof(System) + sizeof(Workspace)` is "), system + workspace);
  // The targets row: "| shipped system + workspace <= 16 KiB | 10,400 + 5,696 = 16,096 bytes |".
  const std::string target = "| shipped system + workspace <= 16 KiB | ";
  const std::size_t row = text.find(target);
  ASSERT_NE(row, std::string::npos);
  std::string cells;
  for (std::size_t i = row + target.size(); i < text.size() && text[i] != '|'; ++i)
    if (text[i] != ',') cells += text[i];
  long a = -1, b = -1, total = -1;
  ASSERT_EQ(std::sscanf(cells.c_str(), "%ld + %ld = %ld bytes", &a, &b, &total), 3) << cells;
  EXPECT_EQ(a, system);
  EXPECT_EQ(b, workspace);
  EXPECT_EQ(total, system + workspace);
  System s;
  test::build_shipped(s);
  Workspace ws;
  reset(s, ws);
  EXPECT_EQ(detail::WorkspaceAccess::plan(ws).samples_count[0], 101u)
      << "the shipped output's samples must fit the cache";
}

TEST(ZeroHeap, TenThousandEvaluationsAllocateNothing) {
  System s;
  test::build_shipped(s);
  Workspace ws;
  std::array<Scalar, 1> y{};
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0, 1);
  std::array<std::array<Scalar, 3>, 64> inputs{};
  for (auto& x : inputs) x = {1700 * u(rng), 0.07 * u(rng), 0.02 + 0.06 * u(rng)};
  for (Defuzzifier method : {Defuzzifier::kCentroid, Defuzzifier::kCentroidExact}) {
    s.outputs[0].defuzzifier = method;
    stiffis::test::AllocationScope scope;
    reset(s, ws);
    double sum = 0;
    for (int k = 0; k < 10000; ++k) {  // readme-tests: zero-heap 10,000
      ASSERT_EQ(evaluate(s, ws, inputs[static_cast<std::size_t>(k) % inputs.size()], y),
                EvalStatus::kOk);
      sum += y[0];
    }
    EXPECT_EQ(scope.count(), 0u);  // readme-tests: zero-heap 0
    EXPECT_GT(sum, 0);
  }
}

// The sampled centroid's error against the exact one, in units of the range, must follow the
// order of its weighting. Trapezoid weights: O(1/N^2), the constant error (N-1)^2 / range
// measured 0.04 .. 0.42 over these inputs, asserted <= 1 (2.4x margin) at every N; the order
// between N = 1001 and 10001 measured 2.0 .. 2.7, asserted >= 1.8 (at N = 101 the cells are a
// third of a unit wide and where the kinks of the clipped terms fall in them dominates, so the
// order is taken where it is asymptotic). Point weights (MATLAB): the end samples weigh 1
// instead of 1/2, an O(1/N) bias: constant error (N-1) / range measured 0.018 .. 0.21, asserted
// <= 0.5; order between successive N measured 1.00, asserted in [0.9, 1.1], so a point-weighted
// sum that converged faster (a trapezoid in its place) fails too.
TEST(ExactCentroid, SampledCentroidConvergesToIt) {
  System s;
  test::build_shipped(s);
  const double range = s.outputs[0].range.max - s.outputs[0].range.min;
  const std::array<std::array<Scalar, 3>, 4> points{
      {{700, 0.028, 0.05}, {1234, 0.017, 0.061}, {150, 0.05, 0.03}, {1000, 0.045, 0.04}}};
  // readme-tests: exact-vs 101 1001 10001
  constexpr std::array<std::uint32_t, 3> kSamples{101u, 1001u, 10001u};
  for (const auto& x : points) {
    s.outputs[0].defuzzifier = Defuzzifier::kCentroidExact;
    const Scalar exact = eval1(s, {x[0], x[1], x[2]});
    s.outputs[0].defuzzifier = Defuzzifier::kCentroid;
    std::printf("exact %.15f:", exact);
    for (SampleWeighting weighting : {SampleWeighting::kTrapezoid, SampleWeighting::kPoint}) {
      const bool trapezoid = weighting == SampleWeighting::kTrapezoid;
      s.outputs[0].weighting = weighting;
      std::array<double, 3> error{};
      for (std::size_t k = 0; k < kSamples.size(); ++k) {
        s.outputs[0].sample_count = kSamples[k];
        error[k] = std::abs(eval1(s, {x[0], x[1], x[2]}) - exact) / range;
        const double cells = kSamples[k] - 1.0;
        const double constant = trapezoid ? error[k] * cells * cells : error[k] * cells;
        std::printf("  N=%u %s %.3g (C %.3g)", kSamples[k], trapezoid ? "trapezoid" : "point",
                    error[k] * range, constant);
        // readme-tests: exact-vs 1 0.5
        EXPECT_LE(constant, trapezoid ? 1.0 : 0.5) << "N = " << kSamples[k];
      }
      for (std::size_t k = trapezoid ? 1 : 0; k + 1 < kSamples.size(); ++k) {
        const double order = std::log10(error[k] / error[k + 1]);  // N grows tenfold
        if (trapezoid) {
          // readme-tests: exact-vs 1.8
          EXPECT_GE(order, 1.8) << "N = " << kSamples[k] << " -> " << kSamples[k + 1];
        } else {
          // readme-tests: exact-vs 0.9
          EXPECT_GE(order, 0.9) << "N = " << kSamples[k] << " -> " << kSamples[k + 1];
          // readme-tests: exact-vs 1.1
          EXPECT_LE(order, 1.1) << "N = " << kSamples[k] << " -> " << kSamples[k + 1];
        }
      }
    }
    std::printf("\n");
    s.outputs[0].sample_count = 101;
  }
}

// reset() prepares the shipped output's exact-centroid table (three terms, two overlapping
// pairs); evaluate() reads it and agrees with the breakpoint integrator of the reference plan
// to 1e-12 of the range (same integrals, different rounding order). Product implication gets no
// table and takes the integrator itself.
TEST(ExactCentroid, PreparedTableAgreesWithTheBreakpointIntegrator) {
  System s;
  test::build_shipped(s);
  s.outputs[0].defuzzifier = Defuzzifier::kCentroidExact;
  Workspace prepared, cold;
  reset(s, prepared);
  detail::reset_reference(s, cold);
  EXPECT_EQ(detail::WorkspaceAccess::plan(prepared).exact_groups[0], 5u)
      << "less, moderate, high, less+moderate, moderate+high";
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  for (Implication imp : {Implication::kMin, Implication::kProduct}) {
    s.blocks[0].implication = imp;
    reset(s, prepared);
    detail::reset_reference(s, cold);
    EXPECT_EQ(detail::WorkspaceAccess::plan(prepared).exact_groups[0] != 0,
              imp == Implication::kMin);
    // readme-tests: fast-strategies 300
    for (int k = 0; k < 300; ++k) {
      // Some inputs beyond the ranges (clamped), some on the terms' centres.
      std::array<Scalar, 3> x{1700 * u(rng) - 50, 0.07 * u(rng) - 0.005, 0.02 + 0.06 * u(rng)};
      if (k % 10 == 0) x = {800, 0.03, 0.0485};
      std::array<Scalar, 1> a{}, b{};
      stiffis::test::AllocationScope scope;
      ASSERT_EQ(evaluate(s, prepared, x, a), EvalStatus::kOk);
      EXPECT_EQ(scope.count(), 0u);
      ASSERT_EQ(evaluate(s, cold, x, b), EvalStatus::kOk);
      // readme-tests: fast-strategies 1e-12
      EXPECT_NEAR(a[0], b[0], 1e-12 * 32.6) << "input " << k;
    }
  }
}

// The one Breakpoints of the exact integrator and the piecewise-linear walks: only interior
// points (never NaN, never an end), sorted without repeats, and past the capacity dropped with
// `overflow` raised so that the caller can fall back.
TEST(Breakpoints, KeepInteriorPointsSortedOnceAndFlagOverflow) {
  detail::Breakpoints<4> bp;
  bp.lo = 0;
  bp.hi = 10;
  for (Scalar v :
       {Scalar(0), Scalar(10), Scalar(-1), Scalar(NAN), Scalar(7), Scalar(3), Scalar(7)}) {
    bp.add(v);
  }
  EXPECT_EQ(bp.count, 3u);
  EXPECT_FALSE(bp.overflow);
  bp.sort_unique();
  ASSERT_EQ(bp.count, 2u);
  EXPECT_EQ(bp.x[0], 3);
  EXPECT_EQ(bp.x[1], 7);
  bp.add(5);
  bp.add(1);
  EXPECT_FALSE(bp.overflow);
  bp.add(2);
  EXPECT_TRUE(bp.overflow);
  EXPECT_EQ(bp.count, 4u);
  bp.sort_unique();
  EXPECT_EQ(bp.x[0], 1);
  EXPECT_EQ(bp.x[3], 7);
}

TEST(ExactCentroid, GaussianMomentsByQuadrature) {
  // An unclipped Gaussian (mean 5, sigma 1) on [0, 10]: area sqrt(2 pi) erf(5 / sqrt 2).
  System s;
  detail::AggregatedSet set;
  set.system = &s;
  MembershipFunction g;
  g.kind = MembershipKind::kGaussian;
  g.params = {5, 1, 0, 0};
  set.contributions[0] = {&g, 1, Implication::kMin, Hedge::kNone, false};
  set.count = 1;
  const detail::Moments m = detail::exact_moments(set, 0, 10);
  const double area = std::sqrt(2 * M_PI) * std::erf(5 / std::sqrt(2.0));
  EXPECT_NEAR(m.area, area, 1e-13);
  EXPECT_NEAR(m.moment / m.area, 5.0, 1e-13);
  // Clipped at 0.5 between the crossings mean +- sigma sqrt(2 ln 2); asymmetric range [3, 10].
  set.contributions[0].strength = 0.5;
  const detail::Moments c = detail::exact_moments(set, 3, 10);
  const double w = std::sqrt(2 * std::log(2.0));
  const double tails =
      std::sqrt(2 * M_PI) * (std::erf(-w / std::sqrt(2.0)) - std::erf(-2 / std::sqrt(2.0))) / 2 +
      std::sqrt(2 * M_PI) * (std::erf(5 / std::sqrt(2.0)) - std::erf(w / std::sqrt(2.0))) / 2;
  EXPECT_NEAR(c.area, tails + 0.5 * 2 * w, 1e-12);
}

}  // namespace
}  // namespace stiffis::fuzzy
