#pragma once
// MATLAB .fis words for the engine's enums: the one table fis_reader.cpp reads with and
// fis_writer.cpp writes with (see spelling.h). An enum value missing here has no .fis word; the
// writer refuses such a system before it writes. Internal to ruleformat.

#include <stiffis/fuzzy/system.h>

#include <array>
#include <cstdint>
#include <string_view>

#include "spelling.h"

namespace stiffis::ruleformat::detail {

inline constexpr std::array<Spelling<fuzzy::AndOperator>, 3> kFisAnd{{
    {fuzzy::AndOperator::kMin, "min"},
    {fuzzy::AndOperator::kProduct, "prod"},
    {fuzzy::AndOperator::kBoundedDifference, "bounded_difference"},
}};

inline constexpr std::array<Spelling<fuzzy::OrOperator>, 3> kFisOr{{
    {fuzzy::OrOperator::kMax, "max"},
    {fuzzy::OrOperator::kProbabilisticOr, "probor"},
    {fuzzy::OrOperator::kBoundedSum, "bounded_sum"},
}};

/// ImpMethod.
inline constexpr std::array<Spelling<fuzzy::Implication>, 2> kFisImp{{
    {fuzzy::Implication::kMin, "min"},
    {fuzzy::Implication::kProduct, "prod"},
}};

/// AggMethod. MATLAB's unbounded 'sum' is not here: the engine has no such aggregation, and the
/// reader names the two it does have.
inline constexpr std::array<Spelling<fuzzy::Aggregation>, 4> kFisAgg{{
    {fuzzy::Aggregation::kMax, "max"},
    {fuzzy::Aggregation::kProbabilisticOr, "probor"},
    {fuzzy::Aggregation::kBoundedSum, "bounded_sum"},
    {fuzzy::Aggregation::kNormalizedSum, "normalized_sum"},
}};

/// DefuzzMethod. COG_EXACT and COGS have no Mamdani .fis word ('wtaver' is Sugeno's).
inline constexpr std::array<Spelling<fuzzy::Defuzzifier>, 5> kFisDefuzz{{
    {fuzzy::Defuzzifier::kCentroid, "centroid"},
    {fuzzy::Defuzzifier::kBisector, "bisector"},
    {fuzzy::Defuzzifier::kMeanOfMaximum, "mom"},
    {fuzzy::Defuzzifier::kSmallestOfMaximum, "som"},
    {fuzzy::Defuzzifier::kLargestOfMaximum, "lom"},
}};

/// Membership function types; point lists ('discretemf') have a syntax of their own, and
/// Mamdani .fis has no singleton.
// MATLAB's parameter orders (gaussmf is [sigma c], not [c sigma]).
inline constexpr std::array<ShapeSpelling, 6> kFisMfs{{
    {"trimf", fuzzy::MembershipKind::kTriangle, 3, {0, 1, 2, 0}, "[a b c]"},
    {"trapmf", fuzzy::MembershipKind::kTrapezoid, 4, {0, 1, 2, 3}, "[a b c d]"},
    {"gaussmf", fuzzy::MembershipKind::kGaussian, 2, {1, 0, 0, 0}, "[sigma c]"},
    {"gauss2mf", fuzzy::MembershipKind::kGaussian2, 4, {1, 0, 3, 2}, "[sigma1 c1 sigma2 c2]"},
    {"gbellmf", fuzzy::MembershipKind::kBell, 3, {0, 1, 2, 0}, "[a b c]"},
    {"sigmf", fuzzy::MembershipKind::kSigmoid, 2, {0, 1, 0, 0}, "[a c]"},
}};

/// A hedge in a rule code: the fraction after the term index (Octave's fuzzy-logic-toolkit).
struct HedgeCode {
  fuzzy::Hedge hedge;
  const char* suffix;  ///< as the writer prints it after the integer part ("" for none)
  double fraction;     ///< the value the reader recognises, within its tolerance
};

inline constexpr std::array<HedgeCode, 5> kFisHedges{{
    {fuzzy::Hedge::kNone, "", 0.0},
    {fuzzy::Hedge::kSomewhat, ".05", 0.05},
    {fuzzy::Hedge::kVery, ".2", 0.2},
    {fuzzy::Hedge::kExtremely, ".3", 0.3},
    {fuzzy::Hedge::kVeryVery, ".4", 0.4},
}};

}  // namespace stiffis::ruleformat::detail
