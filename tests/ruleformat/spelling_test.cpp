// Every enum value a rule format has a word for, written and read back through that format: the
// System comes back equal and the file holds the expected word. This catches a writer that
// finds words by enum position (an enum reordered), a word missing from a format's table, and two
// words swapped in a table (reader and writer would agree with each other, but not with other
// tools). A value .fis cannot express must be refused by its writer, not written wrong.
// The lists below are complete: every raw value fuzzy::validate() accepts must have a case.
#include <gtest/gtest.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/rule_writer.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using fuzzy::System;
using test::expect_same_system;
using test::make_system;

// Two inputs (a .fis rule names an input at most once), one output, one rule block.
constexpr std::string_view kBase = R"(FUNCTION_BLOCK trip
VAR_INPUT
  x : REAL;
  z : REAL;
END_VAR
VAR_OUTPUT
  y : REAL;
END_VAR
FUZZIFY x
  RANGE := (0 .. 10);
  TERM a := Triangle 0 2 4;
  TERM b := Triangle 3 6 10;
END_FUZZIFY
FUZZIFY z
  RANGE := (0 .. 10);
  TERM a := Triangle 0 2 4;
  TERM b := Triangle 3 6 10;
END_FUZZIFY
DEFUZZIFY y
  RANGE := (0 .. 10);
  TERM a := Triangle 0 2 4;
  TERM b := Triangle 3 6 10;
  METHOD : COG;
END_DEFUZZIFY
RULEBLOCK r
  AND : MIN;
  OR : MAX;
  ACT : MIN;
  ACCU : MAX;
  RULE 1 : IF x IS a AND z IS b THEN y IS a;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

/// One value and the text each format must write for it; nullptr: that writer must refuse it.
template <class Enum>
struct Case {
  Enum value;
  const char* fcl;
  const char* fis;
};

using Adjust = std::function<void(System&)>;

// Base system, `adjust`ed, written in `format`, read back: equal, with `expected` in the text.
void expect_round_trip(RuleFormat format, const Adjust& adjust, const char* expected) {
  SCOPED_TRACE(format == RuleFormat::kFcl ? "FCL" : ".fis");
  auto system = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load(RuleFormat::kFcl, kBase, *system, error)) << error.message();
  adjust(*system);
  ASSERT_TRUE(fuzzy::validate(*system, error)) << error.message();
  static std::array<char, 1 << 14> buffer;
  BufferSink sink(buffer);
  const bool written = write(format, *system, sink, error);
  if (expected == nullptr) {
    EXPECT_FALSE(written) << "expected a refusal, got:\n" << sink.view();
    return;
  }
  ASSERT_TRUE(written) << error.message();
  const std::string text(sink.view());
  EXPECT_NE(text.find(expected), std::string::npos) << "no '" << expected << "' in:\n" << text;
  auto back = make_system();
  ASSERT_TRUE(load(format, text, *back, error))
      << error.where.line << ":" << error.where.column << ": " << error.message() << "\n"
      << text;
  expect_same_system(*system, *back, /*compare_block_names=*/format == RuleFormat::kFcl);
}

// Each case through both formats, and every raw value validate() accepts listed.
template <class Enum, std::size_t N>
void expect_every_value(const std::array<Case<Enum>, N>& cases,
                        const std::function<Enum&(System&)>& field,
                        const std::function<void(System&, Enum)>& prepare = {}) {
  for (const Case<Enum>& c : cases) {
    SCOPED_TRACE(testing::Message() << "value " << static_cast<unsigned>(c.value));
    const Adjust adjust = [&](System& s) {
      field(s) = c.value;
      if (prepare) prepare(s, c.value);
    };
    expect_round_trip(RuleFormat::kFcl, adjust, c.fcl);
    expect_round_trip(RuleFormat::kFis, adjust, c.fis);
  }
  auto system = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load(RuleFormat::kFcl, kBase, *system, error)) << error.message();
  // readme-tests: spelling 256
  for (unsigned raw = 0; raw < 256; ++raw) {
    const auto value = static_cast<Enum>(raw);
    field(*system) = value;
    if (prepare) prepare(*system, value);
    if (!fuzzy::validate(*system, error)) continue;
    bool listed = false;
    for (const Case<Enum>& c : cases) listed = listed || c.value == value;
    EXPECT_TRUE(listed) << "value " << raw << " is valid but has no case here";
  }
}

TEST(Spelling, EveryAndOperator) {
  using fuzzy::AndOperator;
  constexpr std::array<Case<AndOperator>, 3> kCases{{
      {AndOperator::kMin, "AND : MIN;", "AndMethod='min'"},
      {AndOperator::kProduct, "AND : PROD;", "AndMethod='prod'"},
      {AndOperator::kBoundedDifference, "AND : BDIF;", "AndMethod='bounded_difference'"},
  }};
  expect_every_value<AndOperator>(
      kCases, [](System & s) -> auto& { return s.blocks[0].and_operator; });
}

TEST(Spelling, EveryOrOperator) {
  using fuzzy::OrOperator;
  constexpr std::array<Case<OrOperator>, 3> kCases{{
      {OrOperator::kMax, "OR : MAX;", "OrMethod='max'"},
      {OrOperator::kProbabilisticOr, "OR : ASUM;", "OrMethod='probor'"},
      {OrOperator::kBoundedSum, "OR : BSUM;", "OrMethod='bounded_sum'"},
  }};
  expect_every_value<OrOperator>(
      kCases, [](System & s) -> auto& { return s.blocks[0].or_operator; });
}

TEST(Spelling, EveryImplication) {
  using fuzzy::Implication;
  constexpr std::array<Case<Implication>, 2> kCases{{
      {Implication::kMin, "ACT : MIN;", "ImpMethod='min'"},
      {Implication::kProduct, "ACT : PROD;", "ImpMethod='prod'"},
  }};
  expect_every_value<Implication>(
      kCases, [](System & s) -> auto& { return s.blocks[0].implication; });
}

TEST(Spelling, EveryAggregation) {
  using fuzzy::Aggregation;
  constexpr std::array<Case<Aggregation>, 4> kCases{{
      {Aggregation::kMax, "ACCU : MAX;", "AggMethod='max'"},
      {Aggregation::kBoundedSum, "ACCU : BSUM;", "AggMethod='bounded_sum'"},
      {Aggregation::kNormalizedSum, "ACCU : NSUM;", "AggMethod='normalized_sum'"},
      {Aggregation::kProbabilisticOr, "ACCU : ASUM;", "AggMethod='probor'"},
  }};
  expect_every_value<Aggregation>(
      kCases, [](System & s) -> auto& { return s.blocks[0].aggregation; });
}

TEST(Spelling, EveryDefuzzifier) {
  using fuzzy::Defuzzifier;
  constexpr std::array<Case<Defuzzifier>, 7> kCases{{
      {Defuzzifier::kCentroid, "METHOD : COG;", "DefuzzMethod='centroid'"},
      {Defuzzifier::kCentroidExact, "METHOD : COG_EXACT;", nullptr},
      {Defuzzifier::kBisector, "METHOD : COA;", "DefuzzMethod='bisector'"},
      {Defuzzifier::kMeanOfMaximum, "METHOD : MM;", "DefuzzMethod='mom'"},
      {Defuzzifier::kSmallestOfMaximum, "METHOD : LM;", "DefuzzMethod='som'"},
      {Defuzzifier::kLargestOfMaximum, "METHOD : RM;", "DefuzzMethod='lom'"},
      {Defuzzifier::kWeightedAverage, "METHOD : COGS;", nullptr},
  }};
  // A weighted average takes singleton conclusions (and every other method refuses them).
  auto prepare = [](System& s, Defuzzifier d) {
    if (d != Defuzzifier::kWeightedAverage) return;
    for (std::uint8_t t = 0; t < s.outputs[0].term_count; ++t) {
      s.outputs[0].terms[t].mf = {};
      s.outputs[0].terms[t].mf.kind = fuzzy::MembershipKind::kSingleton;
      s.outputs[0].terms[t].mf.params[0] = 2 + 4 * t;
    }
  };
  expect_every_value<Defuzzifier>(
      kCases, [](System & s) -> auto& { return s.outputs[0].defuzzifier; }, prepare);
}

TEST(Spelling, EveryWeighting) {
  using fuzzy::SampleWeighting;
  constexpr std::array<Case<SampleWeighting>, 3> kCases{{
      {SampleWeighting::kPoint, "WEIGHTING := POINT;", "DefuzzMethod='centroid'"},
      {SampleWeighting::kTrapezoid, "WEIGHTING := TRAPEZOID;", nullptr},
      {SampleWeighting::kMidpoint, "WEIGHTING := MIDPOINT;", nullptr},
  }};
  expect_every_value<SampleWeighting>(
      kCases, [](System & s) -> auto& { return s.outputs[0].weighting; });
}

TEST(Spelling, EveryDefaultPolicy) {
  using fuzzy::DefaultPolicy;
  constexpr std::array<Case<DefaultPolicy>, 3> kCases{{
      {DefaultPolicy::kRangeMidpoint, "END_DEFUZZIFY", "DefuzzMethod='centroid'"},
      {DefaultPolicy::kValue, "DEFAULT := 7.5;", nullptr},
      {DefaultPolicy::kKeepLast, "DEFAULT := NC;", nullptr},
  }};
  auto prepare = [](System& s, DefaultPolicy) { s.outputs[0].default_value = 7.5; };
  expect_every_value<DefaultPolicy>(
      kCases, [](System & s) -> auto& { return s.outputs[0].default_policy; }, prepare);
}

TEST(Spelling, EveryHedge) {
  using fuzzy::Hedge;
  // On input x of the rule (.fis: the code's fraction) and on its conclusion.
  constexpr std::array<Case<Hedge>, 5> kCases{{
      {Hedge::kNone, "IF x IS a AND", "1 2, 1 (1) : 1"},
      {Hedge::kSomewhat, "IF x IS somewhat a AND", "1.05 2, 1.05 (1) : 1"},
      {Hedge::kVery, "IF x IS very a AND", "1.2 2, 1.2 (1) : 1"},
      {Hedge::kExtremely, "IF x IS extremely a AND", "1.3 2, 1.3 (1) : 1"},
      {Hedge::kVeryVery, "IF x IS very very a AND", "1.4 2, 1.4 (1) : 1"},
  }};
  auto prepare = [](System& s, Hedge h) { s.rules[0].consequents[0].hedge = h; };
  expect_every_value<Hedge>(
      kCases, [](System & s) -> auto& { return s.rules[0].tokens[0].hedge; }, prepare);
}

TEST(Spelling, EveryMembershipKind) {
  using fuzzy::MembershipKind;
  // Distinct parameters, so that a parameter order mixed up between the formats shows.
  constexpr std::array<Case<MembershipKind>, 8> kCases{{
      {MembershipKind::kTriangle, "TERM a := Triangle 1 2 3;", "MF1='a':'trimf',[1 2 3]"},
      {MembershipKind::kTrapezoid, "TERM a := Trapezoid 1 2 3 4;", "MF1='a':'trapmf',[1 2 3 4]"},
      {MembershipKind::kGaussian, "TERM a := Gaussian 5 0.5;", "MF1='a':'gaussmf',[0.5 5]"},
      {MembershipKind::kGaussian2, "TERM a := GaussianProduct 4 0.5 6 0.7;",
       "MF1='a':'gauss2mf',[0.5 4 0.7 6]"},
      {MembershipKind::kBell, "TERM a := Bell 5 2 3;", "MF1='a':'gbellmf',[2 3 5]"},
      {MembershipKind::kSigmoid, "TERM a := Sigmoid 5 4;", "MF1='a':'sigmf',[4 5]"},
      {MembershipKind::kSingleton, "TERM a := 5;", nullptr},
      {MembershipKind::kPointList, "TERM a := (0, 0) (5, 1) (10, 0);",
       "MF1='a':'discretemf',[0 0 5 1 10 0]"},
  }};
  auto prepare = [](System& s, MembershipKind kind) {
    auto& mf = s.inputs[0].terms[0].mf;
    switch (kind) {
      case MembershipKind::kTriangle:
        mf.params = {1, 2, 3, 0};
        break;
      case MembershipKind::kTrapezoid:
        mf.params = {1, 2, 3, 4};
        break;
      case MembershipKind::kGaussian:
        mf.params = {5, 0.5, 0, 0};
        break;
      case MembershipKind::kGaussian2:
        mf.params = {4, 0.5, 6, 0.7};
        break;
      case MembershipKind::kBell:  // width, slope, centre
        mf.params = {2, 3, 5, 0};
        break;
      case MembershipKind::kSigmoid:  // slope, inflection
        mf.params = {4, 5, 0, 0};
        break;
      case MembershipKind::kSingleton:
        mf.params = {5, 0, 0, 0};
        break;
      case MembershipKind::kPointList:
        mf.params = {};
        mf.first_point = 0;
        mf.point_count = 3;
        s.points[0] = {0, 0};
        s.points[1] = {5, 1};
        s.points[2] = {10, 0};
        s.point_count = 3;
        break;
    }
  };
  expect_every_value<MembershipKind>(
      kCases, [](System & s) -> auto& { return s.inputs[0].terms[0].mf.kind; }, prepare);
}

}  // namespace
}  // namespace stiffis::ruleformat
