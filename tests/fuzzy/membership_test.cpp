// Membership functions, connectives and hedges against hand-computed values.

#include <stiffis/fuzzy/membership.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <stiffis/fuzzy/operators.h>
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

MembershipFunction mf(MembershipKind kind, std::initializer_list<Scalar> p) {
  MembershipFunction m;
  m.kind = kind;
  std::size_t i = 0;
  for (Scalar v : p) m.params[i++] = v;
  return m;
}

const System kEmpty{};

TEST(Membership, TriangleFlanksPeakAndOutside) {
  const auto t = mf(MembershipKind::kTriangle, {1, 3, 7});
  EXPECT_EQ(membership(kEmpty, t, 0.5), 0.0);
  EXPECT_EQ(membership(kEmpty, t, 1), 0.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, t, 2), 0.5);
  EXPECT_EQ(membership(kEmpty, t, 3), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, t, 6), 0.25);
  EXPECT_EQ(membership(kEmpty, t, 7), 0.0);
  EXPECT_EQ(membership(kEmpty, t, 8), 0.0);
}

TEST(Membership, TriangleWithVerticalFlankIsOneAtTheFoot) {
  // MATLAB trimf [0 0 4]: 1 at 0, linear down to 4, 0 left of 0.
  const auto t = mf(MembershipKind::kTriangle, {0, 0, 4});
  EXPECT_EQ(membership(kEmpty, t, -1e-9), 0.0);
  EXPECT_EQ(membership(kEmpty, t, 0), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, t, 1), 0.75);
}

TEST(Membership, Trapezoid) {
  const auto t = mf(MembershipKind::kTrapezoid, {0, 2, 4, 8});
  EXPECT_EQ(membership(kEmpty, t, -1), 0.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, t, 1), 0.5);
  EXPECT_EQ(membership(kEmpty, t, 2), 1.0);
  EXPECT_EQ(membership(kEmpty, t, 3), 1.0);
  EXPECT_EQ(membership(kEmpty, t, 4), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, t, 7), 0.25);
  EXPECT_EQ(membership(kEmpty, t, 8), 0.0);
  // Shoulder (MATLAB trapmf [0 0 1 2]).
  const auto shoulder = mf(MembershipKind::kTrapezoid, {0, 0, 1, 2});
  EXPECT_EQ(membership(kEmpty, shoulder, 0), 1.0);
}

TEST(Membership, GaussianMatlabGaussmf) {
  const auto g = mf(MembershipKind::kGaussian, {5, 2});
  EXPECT_EQ(membership(kEmpty, g, 5), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, g, 7), std::exp(-0.5));
  EXPECT_DOUBLE_EQ(membership(kEmpty, g, 1), std::exp(-2.0));
}

TEST(Membership, TwoSidedGaussianIsOneBetweenMeans) {
  const auto g = mf(MembershipKind::kGaussian2, {2, 1, 4, 0.5});
  EXPECT_DOUBLE_EQ(membership(kEmpty, g, 1), std::exp(-0.5));
  EXPECT_EQ(membership(kEmpty, g, 3), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, g, 4.5), std::exp(-0.5));
  // Means crossed (MATLAB gauss2mf allows it): product of both flanks in the middle.
  const auto crossed = mf(MembershipKind::kGaussian2, {4, 1, 2, 1});
  EXPECT_DOUBLE_EQ(membership(kEmpty, crossed, 3), std::exp(-0.5) * std::exp(-0.5));
}

TEST(Membership, BellMatlabGbellmf) {
  const auto b = mf(MembershipKind::kBell, {2, 3, 6});  // width, slope, centre
  EXPECT_EQ(membership(kEmpty, b, 6), 1.0);
  EXPECT_DOUBLE_EQ(membership(kEmpty, b, 8), 0.5);  // |x - c| = a gives 1/2 for any slope
  EXPECT_DOUBLE_EQ(membership(kEmpty, b, 10), 1.0 / (1.0 + std::pow(2.0, 6.0)));
}

TEST(Membership, SigmoidMatlabSigmf) {
  const auto s = mf(MembershipKind::kSigmoid, {2, 4});  // slope, inflection
  EXPECT_DOUBLE_EQ(membership(kEmpty, s, 4), 0.5);
  EXPECT_DOUBLE_EQ(membership(kEmpty, s, 5), 1.0 / (1.0 + std::exp(-2.0)));
  const auto falling = mf(MembershipKind::kSigmoid, {-2, 4});
  EXPECT_DOUBLE_EQ(membership(kEmpty, falling, 5), 1.0 / (1.0 + std::exp(2.0)));
}

TEST(Membership, SingletonOnlyAtItsValue) {
  const auto s = mf(MembershipKind::kSingleton, {2.5});
  EXPECT_EQ(membership(kEmpty, s, 2.5), 1.0);
  EXPECT_EQ(membership(kEmpty, s, 2.5000001), 0.0);
}

TEST(Membership, PointListInterpolatesAndIsFlatBeyondTheEnds) {
  test::Builder b;
  const int v = b.input("x", 0, 10);
  b.points(false, v, "p", {{1, 0.2}, {3, 1.0}, {6, 0.4}, {8, 0.4}});
  const System& s = b.get();
  const MembershipFunction& p = s.inputs[0].terms[0].mf;
  EXPECT_DOUBLE_EQ(membership(s, p, 0), 0.2);
  EXPECT_DOUBLE_EQ(membership(s, p, 1), 0.2);
  EXPECT_DOUBLE_EQ(membership(s, p, 2), 0.6);
  EXPECT_DOUBLE_EQ(membership(s, p, 3), 1.0);
  EXPECT_DOUBLE_EQ(membership(s, p, 4.5), 0.7);
  EXPECT_DOUBLE_EQ(membership(s, p, 7), 0.4);
  EXPECT_DOUBLE_EQ(membership(s, p, 9), 0.4);
}

TEST(Membership, NanPropagates) {
  EXPECT_TRUE(std::isnan(membership(kEmpty, mf(MembershipKind::kTriangle, {0, 1, 2}),
                                    std::numeric_limits<Scalar>::quiet_NaN())));
}

TEST(Operators, AndOrImplicationAggregation) {
  EXPECT_EQ(apply_and(AndOperator::kMin, 0.3, 0.6), 0.3);
  EXPECT_DOUBLE_EQ(apply_and(AndOperator::kProduct, 0.3, 0.6), 0.18);
  EXPECT_EQ(apply_and(AndOperator::kBoundedDifference, 0.3, 0.6), 0.0);
  EXPECT_DOUBLE_EQ(apply_and(AndOperator::kBoundedDifference, 0.7, 0.6), 0.3);
  EXPECT_EQ(apply_or(OrOperator::kMax, 0.3, 0.6), 0.6);
  EXPECT_DOUBLE_EQ(apply_or(OrOperator::kProbabilisticOr, 0.3, 0.6), 0.72);
  EXPECT_EQ(apply_or(OrOperator::kBoundedSum, 0.7, 0.6), 1.0);
  EXPECT_DOUBLE_EQ(apply_or(OrOperator::kBoundedSum, 0.3, 0.6), 0.9);
  EXPECT_EQ(apply_implication(Implication::kMin, 0.4, 0.9), 0.4);
  EXPECT_DOUBLE_EQ(apply_implication(Implication::kProduct, 0.4, 0.9), 0.36);
  EXPECT_EQ(apply_aggregation(Aggregation::kMax, 0.4, 0.2), 0.4);
  EXPECT_EQ(apply_aggregation(Aggregation::kBoundedSum, 0.7, 0.6), 1.0);
  EXPECT_DOUBLE_EQ(apply_aggregation(Aggregation::kNormalizedSum, 0.7, 0.6), 1.3);
  EXPECT_DOUBLE_EQ(apply_aggregation(Aggregation::kProbabilisticOr, 0.5, 0.5), 0.75);
}

TEST(Operators, HedgesArePowers) {
  EXPECT_DOUBLE_EQ(apply_hedge(Hedge::kNone, 0.64), 0.64);
  EXPECT_DOUBLE_EQ(apply_hedge(Hedge::kSomewhat, 0.64), 0.8);
  EXPECT_DOUBLE_EQ(apply_hedge(Hedge::kVery, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(apply_hedge(Hedge::kExtremely, 0.5), 0.125);
  EXPECT_DOUBLE_EQ(apply_hedge(Hedge::kVeryVery, 0.5), 0.0625);
}

TEST(Membership, DominantTermIsTheStabilityClass) {
  System s;
  test::build_shipped(s);
  const OutputVariable& out = s.outputs[0];
  EXPECT_EQ(dominant_term(out, s, 1.0), 0);   // less
  EXPECT_EQ(dominant_term(out, s, 16.3), 1);  // moderate
  EXPECT_EQ(dominant_term(out, s, 31.0), 2);  // high
  // Exactly where less and moderate cross the first term wins.
  EXPECT_EQ(dominant_term(OutputVariable{}, s, 1.0), -1);
}

}  // namespace
}  // namespace stiffis::fuzzy
