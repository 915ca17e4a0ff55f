#pragma once
// FCL's words for the engine's enums: the one table fcl_reader.cpp reads with and fcl_writer.cpp
// writes with (see spelling.h). The written word is IEC 61131-7's where it has one and the
// stiffis extension's where it has none (COG_EXACT, WEIGHTING); an alias is fuzzylite's or
// jFuzzyLogic's word for the same thing, which the reader accepts so that their files load.
// Internal to ruleformat.

#include <stiffis/fuzzy/system.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "spelling.h"

namespace stiffis::ruleformat::detail {

inline constexpr std::array<Spelling<fuzzy::AndOperator>, 3> kFclAnd{{
    {fuzzy::AndOperator::kMin, "MIN"},
    {fuzzy::AndOperator::kProduct, "PROD"},
    {fuzzy::AndOperator::kBoundedDifference, "BDIF"},
}};

inline constexpr std::array<Spelling<fuzzy::OrOperator>, 3> kFclOr{{
    {fuzzy::OrOperator::kMax, "MAX"},
    {fuzzy::OrOperator::kProbabilisticOr, "ASUM", "PROBOR"},
    {fuzzy::OrOperator::kBoundedSum, "BSUM"},
}};

/// ACT.
inline constexpr std::array<Spelling<fuzzy::Implication>, 2> kFclAct{{
    {fuzzy::Implication::kMin, "MIN"},
    {fuzzy::Implication::kProduct, "PROD"},
}};

/// ACCU, in a RULEBLOCK (IEC) and in a DEFUZZIFY block (fuzzylite).
inline constexpr std::array<Spelling<fuzzy::Aggregation>, 4> kFclAccu{{
    {fuzzy::Aggregation::kMax, "MAX"},
    {fuzzy::Aggregation::kBoundedSum, "BSUM"},
    {fuzzy::Aggregation::kNormalizedSum, "NSUM"},
    {fuzzy::Aggregation::kProbabilisticOr, "ASUM", "PROBOR"},
}};

/// METHOD; the aliases are fuzzylite's defuzzifier class names.
inline constexpr std::array<Spelling<fuzzy::Defuzzifier>, 7> kFclMethod{{
    {fuzzy::Defuzzifier::kCentroid, "COG", "Centroid"},
    {fuzzy::Defuzzifier::kCentroidExact, "COG_EXACT"},
    {fuzzy::Defuzzifier::kWeightedAverage, "COGS", "WeightedAverage"},
    {fuzzy::Defuzzifier::kBisector, "COA", "Bisector"},
    {fuzzy::Defuzzifier::kSmallestOfMaximum, "LM", "SmallestOfMaximum"},
    {fuzzy::Defuzzifier::kLargestOfMaximum, "RM", "LargestOfMaximum"},
    {fuzzy::Defuzzifier::kMeanOfMaximum, "MM", "MeanOfMaximum"},
}};

/// WEIGHTING (a stiffis extension).
inline constexpr std::array<Spelling<fuzzy::SampleWeighting>, 3> kFclWeighting{{
    {fuzzy::SampleWeighting::kPoint, "POINT"},
    {fuzzy::SampleWeighting::kTrapezoid, "TRAPEZOID"},
    {fuzzy::SampleWeighting::kMidpoint, "MIDPOINT"},
}};

/// Hedges on a term. A reader token is one word: kVeryVery is read as `very` twice.
inline constexpr std::array<Spelling<fuzzy::Hedge>, 4> kFclHedges{{
    {fuzzy::Hedge::kSomewhat, "somewhat"},
    {fuzzy::Hedge::kVery, "very"},
    {fuzzy::Hedge::kVeryVery, "very very"},
    {fuzzy::Hedge::kExtremely, "extremely"},
}};

// jFuzzyLogic's short names first, then fuzzylite's, whose FclExporter output the writer
// follows. Orders checked against jFuzzyLogic's membership-function documentation and fuzzylite
// 6.0 (tests/ruleformat/fcl_test.cpp).
inline constexpr std::array<ShapeSpelling, 11> kFclShapes{{
    {"trian", fuzzy::MembershipKind::kTriangle, 3, {0, 1, 2, 0}, "min mid max", false},
    {"trape", fuzzy::MembershipKind::kTrapezoid, 4, {0, 1, 2, 3}, "min midLow midHigh max", false},
    {"gauss", fuzzy::MembershipKind::kGaussian, 2, {0, 1, 0, 0}, "mean sigma", false},
    {"gbell", fuzzy::MembershipKind::kBell, 3, {0, 1, 2, 0}, "a b mean", false},
    {"sigm", fuzzy::MembershipKind::kSigmoid, 2, {0, 1, 0, 0}, "gain center", false},
    {"Triangle", fuzzy::MembershipKind::kTriangle, 3, {0, 1, 2, 0}, "a b c", true},
    {"Trapezoid", fuzzy::MembershipKind::kTrapezoid, 4, {0, 1, 2, 3}, "a b c d", true},
    {"Gaussian", fuzzy::MembershipKind::kGaussian, 2, {0, 1, 0, 0}, "mean sigma", true},
    {"GaussianProduct",
     fuzzy::MembershipKind::kGaussian2,
     4,
     {0, 1, 2, 3},
     "mean1 sigma1 mean2 sigma2",
     true},
    {"Bell", fuzzy::MembershipKind::kBell, 3, {2, 0, 1, 0}, "center width slope", true},
    {"Sigmoid", fuzzy::MembershipKind::kSigmoid, 2, {1, 0, 0, 0}, "inflection slope", true},
}};

}  // namespace stiffis::ruleformat::detail
