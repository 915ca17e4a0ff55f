// FCL reader and writer: the shipped files, the dialects (IEC, jFuzzyLogic, fuzzylite), the
// stiffis extensions, round trips and zero-heap loading.
#include <stiffis/ruleformat/fcl.h>

#include <gtest/gtest.h>

#include <array>
#include <string>

#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/diagnostic.h>
#include <stiffis/text/rule_writer.h>
#include "allocation_counter.h"
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::expect_same_system;
using test::make_system;
using test::read_source_file;

std::string load_error(const std::string& text) {
  auto system = make_system();
  fuzzy::Diagnostic error;
  if (load_fcl(text, *system, error)) return "loaded";
  char buffer[300];
  return std::string(format_diagnostic("t.fcl", error, buffer));
}

std::string write_text(const fuzzy::System& system) {
  static std::array<char, 1 << 16> buffer;
  BufferSink sink(buffer);
  fuzzy::Diagnostic error;
  EXPECT_TRUE(write_fcl(system, sink, error)) << error.message();
  return std::string(sink.view());
}

TEST(FclShippedFile, LoadsWithTheIssueLiterals) {
  const std::string text = read_source_file("rules/ur5e_stability.fcl");
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(text, *s, error)) << error.where.line << ": " << error.message();
  EXPECT_EQ(s->name.view(), "ur5e_stability");
  ASSERT_EQ(s->input_count, 3);
  ASSERT_EQ(s->output_count, 1);
  const char* names[] = {"stiffness", "deformation", "damping"};
  const double mins[] = {0, 0, 0.027};
  const double maxs[] = {1600, 0.06, 0.07};
  const double mids[] = {800, 0.03, 0.0485};
  const double sigmas[] = {271.78, 0.010192, 0.0073042};
  for (int i = 0; i < 3; ++i) {
    const auto& v = s->inputs[static_cast<std::size_t>(i)];
    EXPECT_EQ(v.name.view(), names[i]);
    EXPECT_EQ(v.range.min, mins[i]);
    EXPECT_EQ(v.range.max, maxs[i]);
    ASSERT_EQ(v.term_count, 3);
    const double centres[] = {mins[i], mids[i], maxs[i]};
    const char* terms[] = {"low", "medium", "high"};
    for (int t = 0; t < 3; ++t) {
      const auto& term = v.terms[static_cast<std::size_t>(t)];
      EXPECT_EQ(term.name.view(), terms[t]);
      EXPECT_EQ(term.mf.kind, fuzzy::MembershipKind::kGaussian);
      EXPECT_EQ(term.mf.params[0], centres[t]);
      EXPECT_EQ(term.mf.params[1], sigmas[i]);
    }
  }
  const auto& out = s->outputs[0];
  EXPECT_EQ(out.name.view(), "stability");
  EXPECT_EQ(out.range.min, 0.0361);
  EXPECT_EQ(out.range.max, 32.61);
  const double tri[3][3] = {
      {-12.99346, 0.0361, 13.06566}, {3.29349, 16.32305, 29.35261}, {19.58044, 32.61, 45.63956}};
  const char* out_terms[] = {"less", "moderate", "high"};
  ASSERT_EQ(out.term_count, 3);
  for (std::size_t t = 0; t < 3; ++t) {
    EXPECT_EQ(out.terms[t].name.view(), out_terms[t]);
    EXPECT_EQ(out.terms[t].mf.kind, fuzzy::MembershipKind::kTriangle);
    for (std::size_t p = 0; p < 3; ++p) EXPECT_EQ(out.terms[t].mf.params[p], tri[t][p]);
  }
  EXPECT_EQ(out.defuzzifier, fuzzy::Defuzzifier::kCentroid);
  EXPECT_EQ(out.sample_count, 101u);
  EXPECT_EQ(out.weighting, fuzzy::SampleWeighting::kPoint);
  EXPECT_EQ(out.default_policy, fuzzy::DefaultPolicy::kRangeMidpoint);
  ASSERT_EQ(s->block_count, 1);
  EXPECT_EQ(s->blocks[0].and_operator, fuzzy::AndOperator::kMin);
  EXPECT_EQ(s->blocks[0].or_operator, fuzzy::OrOperator::kMax);
  EXPECT_EQ(s->blocks[0].implication, fuzzy::Implication::kMin);
  EXPECT_EQ(s->blocks[0].aggregation, fuzzy::Aggregation::kMax);
  // The issue's 27 rules, in S, D, P order (L, M, H = term 0, 1, 2; less/moderate/high = 0/1/2).
  const char* expected =
      "LLL2 LLM1 LLH0 LML2 LMM0 LMH0 LHL0 LHM0 LHH0 MLL2 MLM1 MLH1 MML2 MMM1 MMH1 MHL0 MHM0 "
      "MHH0 HLL2 HLM2 HLH1 HML2 HMM1 HMH1 HHL1 HHM0 HHH0";
  ASSERT_EQ(s->rule_count, 27);
  for (std::size_t r = 0; r < 27; ++r) {
    const auto& rule = s->rules[r];
    const char* code = expected + 5 * r;
    EXPECT_EQ(rule.number, r + 1);
    ASSERT_EQ(rule.token_count, 5);  // S D AND P AND
    for (std::size_t i = 0; i < 3; ++i) {
      const auto& token = rule.tokens[i == 0 ? 0 : 2 * i - 1];
      EXPECT_EQ(token.kind, fuzzy::TokenKind::kTerm);
      EXPECT_EQ(token.variable, i);
      EXPECT_EQ(token.term, std::string("LMH").find(code[i])) << "rule " << r + 1;
    }
    EXPECT_EQ(rule.tokens[2].kind, fuzzy::TokenKind::kAnd);
    EXPECT_EQ(rule.tokens[4].kind, fuzzy::TokenKind::kAnd);
    ASSERT_EQ(rule.consequent_count, 1);
    EXPECT_EQ(rule.consequents[0].term, code[3] - '0') << "rule " << r + 1;
    EXPECT_EQ(rule.weight, 1.0);
  }
}

TEST(FclShippedFile, LoadingFromABufferAllocatesNothing) {
  const std::string text = read_source_file("rules/ur5e_stability.fcl");
  auto s = make_system();
  fuzzy::Diagnostic error;
  bool loaded = false;
  {
    stiffis::test::AllocationScope scope;
    for (int i = 0; i < 10; ++i) loaded = load_fcl(text, *s, error);
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_TRUE(loaded);
  std::array<char, 1 << 15> buffer;
  stiffis::test::AllocationScope scope;
  BufferSink sink(buffer);
  EXPECT_TRUE(write_fcl(*s, sink, error));
  EXPECT_EQ(scope.count(), 0u);
}

TEST(FclShippedFile, AsPrintedLoadsWithItsDefects) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability_as_printed.fcl"), *s, error))
      << error.where.line << ": " << error.message();
  ASSERT_EQ(s->rule_count, 23);
  const int numbers[] = {1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12,
                         13, 14, 15, 16, 22, 23, 24, 25, 26, 27, 28};
  for (std::size_t r = 0; r < 23; ++r) EXPECT_EQ(s->rules[r].number, numbers[r]);
  // 14 and 27 are both MMM with different consequents; 28 is HML -> less.
  EXPECT_EQ(s->rules[13].consequents[0].term, 1);
  EXPECT_EQ(s->rules[21].consequents[0].term, 0);
  EXPECT_EQ(s->rules[22].consequents[0].term, 0);
  EXPECT_EQ(s->rules[22].tokens[0].term, 2);
  EXPECT_EQ(s->rules[22].tokens[1].term, 1);
  EXPECT_EQ(s->rules[22].tokens[3].term, 0);
}

TEST(FclRoundTrip, ShippedFileWritesAndReadsBackTheSameSystem) {
  for (const char* path : {"rules/ur5e_stability.fcl", "rules/ur5e_stability_as_printed.fcl"}) {
    auto a = make_system();
    auto b = make_system();
    fuzzy::Diagnostic error;
    ASSERT_TRUE(load_fcl(read_source_file(path), *a, error)) << error.message();
    const std::string written = write_text(*a);
    ASSERT_TRUE(load_fcl(written, *b, error)) << error.where.line << ": " << error.message() << "\n"
                                              << written;
    expect_same_system(*a, *b);
    EXPECT_EQ(write_text(*b), written);  // the writer is a fixed point
  }
}

const char* kDialects = R"((* every dialect feature at once *)
function_block dialects // jFuzzyLogic comment
var_input
  x : REAL; y : real;
end_var
VAR_OUTPUT z : REAL RANGE := (0 .. 10); w : REAL; END_VAR
FUZZIFY x
  RANGE := (-1 .. 1);
  TERM a := trian -1 0 1; TERM b := Triangle -1 0 1;
  TERM c := gbell 2 4 5; TERM d := Bell 5 2 4;
  TERM e := sigm 4 0.5; TERM f := Sigmoid 0.5 4;
  TERM g := gauss 0.2 0.3;
END_FUZZIFY
FUZZIFY y
  RANGE := (0 .. 1);
  TERM lo := trape 0 0 0.2 0.6; TERM hi := GaussianProduct 0.5 0.1 1 0.2;
  TERM v := Discrete 0 0 1 1;
  TERM h := Gaussian 0.2 0.3;
  TERM i := (0, 0) (0.5, 1)
            (1, 0);
END_FUZZIFY
/* fuzzylite places ACCU here */
DEFUZZIFY z
  TERM p := 2; TERM q := Constant 8;
  METHOD : COGS;
  DEFAULT := NC;
END_DEFUZZIFY
DEFUZZIFY w
  RANGE := (0 .. 1);
  TERM s := Trapezoid 0 0.1 0.2 0.5; TERM t := (0, 0) (1, 1);
  METHOD : COA; ACCU : BSUM; DEFAULT := 0.25; RESOLUTION := 1001; WEIGHTING := TRAPEZOID;
END_DEFUZZIFY
RULEBLOCK first
  AND : PROD;
  ACT : PROD;
  RULE 1 : IF x IS a OR x IS b AND y IS lo THEN z IS p;
  RULE 2 : IF NOT (x IS a OR x IS c) AND y IS NOT hi THEN z IS q, w IS s WITH 0.5;
  RULE 3 : if x is very very g and y is somewhat hi or y is extremely h then w is not t;
  RULE 4 : IF (y IS i) AND (y IS v) THEN z IS p AND w IS very s;
END_RULEBLOCK
RULEBLOCK second
  OR : BSUM;
  RULE 5 : IF x IS d OR (x IS e OR x IS f) THEN w IS t;
END_RULEBLOCK
END_FUNCTION_BLOCK
)";

TEST(FclDialects, EveryFeatureReadsAsSpecified) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(kDialects, *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  const auto& x = s->inputs[0];
  // jFuzzyLogic and fuzzylite spellings land on the same parameters.
  for (std::size_t pair = 0; pair < 3; ++pair) {
    const auto& j = x.terms[2 * pair].mf;
    const auto& f = x.terms[2 * pair + 1].mf;
    EXPECT_EQ(j.kind, f.kind) << pair;
    for (std::size_t p = 0; p < 4; ++p) EXPECT_EQ(j.params[p], f.params[p]) << pair << "/" << p;
  }
  EXPECT_EQ(x.terms[6].mf.kind, s->inputs[1].terms[3].mf.kind);
  EXPECT_EQ(x.terms[6].mf.params, s->inputs[1].terms[3].mf.params);
  EXPECT_EQ(x.terms[2].mf.kind, fuzzy::MembershipKind::kBell);
  EXPECT_EQ(x.terms[2].mf.params[0], 2);    // width a
  EXPECT_EQ(x.terms[2].mf.params[1], 4);    // slope b
  EXPECT_EQ(x.terms[2].mf.params[2], 5);    // centre c
  EXPECT_EQ(x.terms[4].mf.params[0], 4);    // sigmoid slope
  EXPECT_EQ(x.terms[4].mf.params[1], 0.5);  // inflection
  EXPECT_EQ(x.terms[6].mf.params[0], 0.2);  // mean
  EXPECT_EQ(x.terms[6].mf.params[1], 0.3);  // sigma
  EXPECT_EQ(s->inputs[1].terms[4].mf.kind, fuzzy::MembershipKind::kPointList);
  EXPECT_EQ(s->inputs[1].terms[4].mf.point_count, 3);
  EXPECT_EQ(s->inputs[1].terms[1].mf.kind, fuzzy::MembershipKind::kGaussian2);
  EXPECT_EQ(s->outputs[0].range.max, 10);  // RANGE in VAR_OUTPUT
  EXPECT_EQ(s->outputs[0].terms[0].mf.kind, fuzzy::MembershipKind::kSingleton);
  EXPECT_EQ(s->outputs[0].terms[1].mf.kind, fuzzy::MembershipKind::kSingleton);
  EXPECT_EQ(s->outputs[0].defuzzifier, fuzzy::Defuzzifier::kWeightedAverage);
  EXPECT_EQ(s->outputs[0].default_policy, fuzzy::DefaultPolicy::kKeepLast);
  EXPECT_EQ(s->outputs[1].defuzzifier, fuzzy::Defuzzifier::kBisector);
  EXPECT_EQ(s->outputs[1].default_policy, fuzzy::DefaultPolicy::kValue);
  EXPECT_EQ(s->outputs[1].default_value, 0.25);
  EXPECT_EQ(s->outputs[1].sample_count, 1001u);
  EXPECT_EQ(s->outputs[1].weighting, fuzzy::SampleWeighting::kTrapezoid);
  // Operators: OR is AND's dual when absent and vice versa; ACCU from DEFUZZIFY w.
  EXPECT_EQ(s->blocks[0].and_operator, fuzzy::AndOperator::kProduct);
  EXPECT_EQ(s->blocks[0].or_operator, fuzzy::OrOperator::kProbabilisticOr);
  EXPECT_EQ(s->blocks[0].implication, fuzzy::Implication::kProduct);
  EXPECT_EQ(s->blocks[0].aggregation, fuzzy::Aggregation::kBoundedSum);
  EXPECT_EQ(s->blocks[1].and_operator, fuzzy::AndOperator::kBoundedDifference);
  EXPECT_EQ(s->blocks[1].aggregation, fuzzy::Aggregation::kBoundedSum);
  ASSERT_EQ(s->rule_count, 5);
  using K = fuzzy::TokenKind;
  auto kinds = [&](std::size_t r) {
    std::string k;
    for (std::uint8_t t = 0; t < s->rules[r].token_count; ++t) {
      const auto kind = s->rules[r].tokens[t].kind;
      k += kind == K::kTerm ? 't' : kind == K::kAnd ? '&' : kind == K::kOr ? '|' : '!';
    }
    return k;
  };
  EXPECT_EQ(kinds(0), "ttt&|");  // AND binds tighter than OR
  EXPECT_EQ(kinds(1), "tt|!t!&");
  EXPECT_EQ(kinds(2), "tt&t|");
  EXPECT_EQ(kinds(3), "tt&");
  EXPECT_EQ(kinds(4), "ttt||");
  EXPECT_EQ(s->rules[1].weight, 0.5);
  EXPECT_EQ(s->rules[1].consequent_count, 2);
  EXPECT_EQ(s->rules[2].tokens[0].hedge, fuzzy::Hedge::kVeryVery);
  EXPECT_EQ(s->rules[2].tokens[1].hedge, fuzzy::Hedge::kSomewhat);
  EXPECT_EQ(s->rules[2].tokens[3].hedge, fuzzy::Hedge::kExtremely);
  EXPECT_TRUE(s->rules[2].consequents[0].negated);
  EXPECT_EQ(s->rules[3].tokens[1].term, 2);
  EXPECT_EQ(s->rules[3].consequents[1].hedge, fuzzy::Hedge::kVery);
  EXPECT_EQ(s->rules[3].consequent_count, 2);  // fuzzylite's "and" between conclusions
  EXPECT_EQ(s->rules[4].block, 1);

  // And all of it survives a write and a re-read.
  const std::string written = write_text(*s);
  auto again = make_system();
  ASSERT_TRUE(load_fcl(written, *again, error)) << error.message() << "\n" << written;
  expect_same_system(*s, *again);
}

TEST(FclExtensions, CentroidExactAndMidpointWeightingRoundTrip) {
  const char* text = R"(FUNCTION_BLOCK e
VAR_INPUT x : REAL; END_VAR
VAR_OUTPUT y : REAL; u : REAL; END_VAR
FUZZIFY x RANGE := (0 .. 1); TERM a := Triangle 0 0.5 1; END_FUZZIFY
DEFUZZIFY y RANGE := (0 .. 1); TERM b := Triangle 0 0.5 1; METHOD : COG_EXACT; END_DEFUZZIFY
DEFUZZIFY u RANGE := (0 .. 1); TERM b := Triangle 0 0.5 1; METHOD : MM; RESOLUTION := 100;
  WEIGHTING := MIDPOINT; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF x IS a THEN y IS b, u IS b; END_RULEBLOCK
END_FUNCTION_BLOCK)";
  auto s = make_system();
  auto again = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(text, *s, error)) << error.message();
  EXPECT_EQ(s->outputs[0].defuzzifier, fuzzy::Defuzzifier::kCentroidExact);
  EXPECT_EQ(s->outputs[1].weighting, fuzzy::SampleWeighting::kMidpoint);
  EXPECT_EQ(s->outputs[1].sample_count, 100u);
  const std::string written = write_text(*s);
  EXPECT_NE(written.find("METHOD : COG_EXACT;"), std::string::npos);
  EXPECT_NE(written.find("RESOLUTION := 100;"), std::string::npos);
  EXPECT_NE(written.find("WEIGHTING := MIDPOINT;"), std::string::npos);
  ASSERT_TRUE(load_fcl(written, *again, error)) << error.message();
  expect_same_system(*s, *again);
}

// jFuzzyLogic's examples give no RANGE and use point lists: the universe is the terms' hull.
TEST(FclDialects, RangeIsTakenFromFiniteTermsWhenAbsent) {
  const char* text = R"(FUNCTION_BLOCK tipping
VAR_INPUT
  service : REAL;
  food : REAL;
END_VAR
VAR_OUTPUT
  tip : REAL;
END_VAR
FUZZIFY service
  TERM poor := (0, 1) (4, 0) ;
  TERM good := (1, 0) (4,1) (6,1) (9,0);
  TERM excellent := (6, 0) (9, 1);
END_FUZZIFY
FUZZIFY food
  TERM rancid := (0, 1) (1, 1) (3,0) ;
  TERM delicious := (7,0) (9,1);
END_FUZZIFY
DEFUZZIFY tip
  TERM cheap := (0,0) (5,1) (10,0);
  TERM average := trian 10 15 20;
  TERM generous := trian 20 25 30;
  METHOD : COG;
  DEFAULT := 0;
END_DEFUZZIFY
RULEBLOCK No1
  AND : MIN;
  ACT : MIN;
  ACCU : MAX;
  RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;
  RULE 2 : IF service IS good THEN tip IS average;
  RULE 3 : IF service IS excellent AND food IS delicious THEN tip IS generous;
END_RULEBLOCK
END_FUNCTION_BLOCK)";
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(text, *s, error)) << error.where.line << ": " << error.message();
  EXPECT_EQ(s->inputs[0].range.min, 0);
  EXPECT_EQ(s->inputs[0].range.max, 9);
  EXPECT_EQ(s->inputs[1].range.max, 9);
  EXPECT_EQ(s->outputs[0].range.min, 0);
  EXPECT_EQ(s->outputs[0].range.max, 30);
  EXPECT_EQ(s->outputs[0].default_value, 0);
}

TEST(FclWriter, ReportsAFullBufferInsteadOfCutting) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *s, error));
  std::array<char, 512> small;
  BufferSink sink(small);
  EXPECT_FALSE(write_fcl(*s, sink, error));
  EXPECT_TRUE(sink.overflowed());
  EXPECT_EQ(error.message().substr(0, 19), "output does not fit");
}

TEST(FclErrors, NameTheTokenAndTheLocation) {
  EXPECT_EQ(load_error("FUNCTION_BLOCK f\nVAR_INPUT\n  x : REAL;\nEND_VAR\nFUZZIFY x\n"
                       "  RANGE := (0 .. 1);\n  TERM a := trian 0 1;\nEND_FUZZIFY\n"),
            "t.fcl:7:22: error: 'trian' takes 3 parameters (min mid max), found ';'");
  EXPECT_EQ(load_error("FUNCTION_BLOCK f\nVAR_INPUT x : INT; END_VAR"),
            "t.fcl:2:15: error: unsupported type 'INT': fuzzy variables are REAL");
}

TEST(RuleFormat, PicksTheFormatByExtensionAndPrintsCompilerStyle) {
  EXPECT_EQ(format_of("rules/ur5e_stability.fcl"), RuleFormat::kFcl);
  EXPECT_EQ(format_of("A.FIS"), RuleFormat::kFis);
  EXPECT_EQ(format_of("x.txt"), RuleFormat::kUnknown);
  EXPECT_EQ(format_of("fcl"), RuleFormat::kUnknown);
  fuzzy::Diagnostic d;
  d.set({12, 20}, "unknown term '%s' of input '%s'", "hihg", "stiffness");
  char buffer[128];
  EXPECT_EQ(format_diagnostic("r.fcl", d, buffer),
            "r.fcl:12:20: error: unknown term 'hihg' of input 'stiffness'");
  d.set({}, "no location");
  EXPECT_EQ(format_diagnostic("r.fcl", d, buffer), "r.fcl: error: no location");
  char tiny[8];
  EXPECT_EQ(format_diagnostic("r.fcl", d, tiny), "r.fcl: ");
  auto s = make_system();
  EXPECT_FALSE(load(RuleFormat::kUnknown, "", *s, d));
}

}  // namespace
}  // namespace stiffis::ruleformat
