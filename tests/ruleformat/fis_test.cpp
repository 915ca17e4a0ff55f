// .fis reader and writer: the committed twin is the exporter's output, both twins load to the
// same System and evaluate identically, MATLAB's codes (NOT, don't care, hedges, weights).
#include <stiffis/ruleformat/fis.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/rule_writer.h>
#include "allocation_counter.h"
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::expect_same_system;
using test::make_system;
using test::read_source_file;

std::string write_fis_text(const fuzzy::System& system) {
  static std::array<char, 1 << 16> buffer;
  BufferSink sink(buffer);
  fuzzy::Diagnostic error;
  EXPECT_TRUE(write_fis(system, sink, error)) << error.message();
  return std::string(sink.view());
}

// Set STIFFIS_REGENERATE=1 to rewrite rules/ur5e_stability.fis from the .fcl (then review the
// diff and commit it); otherwise the committed file must equal the exporter's output byte for
// byte.
TEST(FisTwin, CommittedFileIsTheExportersOutput) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *s, error)) << error.message();
  const std::string exported = write_fis_text(*s);
  if (const char* flag = std::getenv("STIFFIS_REGENERATE"); flag && std::string(flag) == "1") {
    std::ofstream(STIFFIS_SOURCE_DIR "/rules/ur5e_stability.fis", std::ios::binary) << exported;
  }
  EXPECT_EQ(read_source_file("rules/ur5e_stability.fis"), exported);
}

TEST(FisTwin, BothTwinsLoadToTheSameSystemAndTheSameOutputs) {
  auto fcl = make_system();
  auto fis = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *fcl, error))
      << error.message();
  ASSERT_TRUE(load_fis(read_source_file("rules/ur5e_stability.fis"), *fis, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  expect_same_system(*fcl, *fis, /*compare_block_names=*/false);

  auto ws_fcl = std::make_unique<fuzzy::Workspace>();
  auto ws_fis = std::make_unique<fuzzy::Workspace>();
  fuzzy::reset(*fcl, *ws_fcl);
  fuzzy::reset(*fis, *ws_fis);
  std::mt19937_64 random(2026);
  std::uniform_real_distribution<double> unit(-0.05, 1.05);  // a little outside: clamping too
  // readme-tests: fcl-vs 5,000
  for (int i = 0; i < 5000; ++i) {
    const std::array<double, 3> in{unit(random) * 1600, unit(random) * 0.06,
                                   0.027 + unit(random) * 0.043};
    std::array<double, 1> a{}, b{};
    ASSERT_EQ(fuzzy::evaluate(*fcl, *ws_fcl, in, a), fuzzy::EvalStatus::kOk);
    ASSERT_EQ(fuzzy::evaluate(*fis, *ws_fis, in, b), fuzzy::EvalStatus::kOk);
    ASSERT_EQ(a[0], b[0]) << in[0] << " " << in[1] << " " << in[2];  // bit-identical
    ASSERT_EQ(ws_fcl->report().output_flags[0], ws_fis->report().output_flags[0]);
  }
}

TEST(FisReader, LoadingFromABufferAllocatesNothing) {
  const std::string text = read_source_file("rules/ur5e_stability.fis");
  auto s = make_system();
  fuzzy::Diagnostic error;
  stiffis::test::AllocationScope scope;
  for (int i = 0; i < 10; ++i) EXPECT_TRUE(load_fis(text, *s, error));
  EXPECT_EQ(scope.count(), 0u);
}

const char* kCodes = R"(% MATLAB codes: NOT, don't care, hedges, OR, weights, every MF type
[System]
Name='codes'
Type='mamdani'
Version=2.0
NumInputs=2
NumOutputs=2
NumRules=4
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='probor'
DefuzzMethod='mom'

[Input1]
Name='x'
Range=[0 10]
NumMFs=4
MF1='g':'gaussmf',[1.5 3]
MF2='g2':'gauss2mf',[1 2 0.5 4]
MF3='b':'gbellmf',[2 4 6]
MF4='s':'sigmf',[3 5]

[Input2]
Name='y'
Range=[-1 1]
NumMFs=3
MF1='t':'trimf',[-1 0 1]
MF2='z':'trapmf',[-1 -1 0 0.5]
MF3='p':'discretemf',[-1 0 0 1 1 0]

[Output1]
Name='u'
Range=[0 1]
NumMFs=2
MF1='lo':'trimf',[0 0 1]
MF2='hi':'trimf',[0 1 1]

[Output2]
Name='v'
Range=[0 1]
NumMFs=1
MF1='m':'trimf',[0 0.5 1]

[Rules]
1 -2, 1 0 (1) : 1
-3.2 0, 2 1 (0.5) : 1
4.05 3.3, -1.4 1 (1) : 2
2 1.4, 0 -1 (0.25) : 2
)";

TEST(FisReader, DecodesMatlabParameterOrdersAndRuleCodes) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fis(kCodes, *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  const auto& x = s->inputs[0];
  EXPECT_EQ(x.terms[0].mf.kind, fuzzy::MembershipKind::kGaussian);
  EXPECT_EQ(x.terms[0].mf.params[0], 3);    // mean (gaussmf's second parameter)
  EXPECT_EQ(x.terms[0].mf.params[1], 1.5);  // sigma (its first)
  EXPECT_EQ(x.terms[1].mf.params[0], 2);    // mean1
  EXPECT_EQ(x.terms[1].mf.params[1], 1);    // sigma1
  EXPECT_EQ(x.terms[1].mf.params[2], 4);    // mean2
  EXPECT_EQ(x.terms[1].mf.params[3], 0.5);  // sigma2
  EXPECT_EQ(x.terms[2].mf.params[0], 2);
  EXPECT_EQ(x.terms[2].mf.params[2], 6);
  EXPECT_EQ(x.terms[3].mf.params[0], 3);  // slope a
  EXPECT_EQ(x.terms[3].mf.params[1], 5);  // inflection c
  EXPECT_EQ(s->inputs[1].terms[2].mf.kind, fuzzy::MembershipKind::kPointList);
  EXPECT_EQ(s->blocks[0].and_operator, fuzzy::AndOperator::kProduct);
  EXPECT_EQ(s->blocks[0].or_operator, fuzzy::OrOperator::kProbabilisticOr);
  EXPECT_EQ(s->blocks[0].implication, fuzzy::Implication::kProduct);
  EXPECT_EQ(s->blocks[0].aggregation, fuzzy::Aggregation::kProbabilisticOr);
  EXPECT_EQ(s->outputs[1].defuzzifier, fuzzy::Defuzzifier::kMeanOfMaximum);
  ASSERT_EQ(s->rule_count, 4);
  const auto& r0 = s->rules[0];  // x is g AND y is NOT z
  ASSERT_EQ(r0.token_count, 4);
  EXPECT_EQ(r0.tokens[1].term, 1);
  EXPECT_EQ(r0.tokens[2].kind, fuzzy::TokenKind::kNot);
  EXPECT_EQ(r0.tokens[3].kind, fuzzy::TokenKind::kAnd);
  const auto& r1 = s->rules[1];  // NOT very b, y don't care; two conclusions; weight 0.5
  ASSERT_EQ(r1.token_count, 2);
  EXPECT_EQ(r1.tokens[0].term, 2);
  EXPECT_EQ(r1.tokens[0].hedge, fuzzy::Hedge::kVery);
  EXPECT_EQ(r1.consequent_count, 2);
  EXPECT_EQ(r1.weight, 0.5);
  const auto& r2 = s->rules[2];
  EXPECT_EQ(r2.tokens[0].hedge, fuzzy::Hedge::kSomewhat);
  EXPECT_EQ(r2.tokens[1].hedge, fuzzy::Hedge::kExtremely);
  EXPECT_EQ(r2.tokens[2].kind, fuzzy::TokenKind::kOr);
  EXPECT_TRUE(r2.consequents[0].negated);
  EXPECT_EQ(r2.consequents[0].hedge, fuzzy::Hedge::kVeryVery);
  EXPECT_EQ(s->rules[3].consequents[0].variable, 1);
  EXPECT_EQ(s->rules[3].consequents[0].negated, true);

  // Round trip .fis -> System -> .fis -> System, and through FCL as well.
  const std::string written = write_fis_text(*s);
  auto again = make_system();
  ASSERT_TRUE(load_fis(written, *again, error)) << error.message() << "\n" << written;
  expect_same_system(*s, *again, false);
  EXPECT_EQ(write_fis_text(*again), written);
  std::array<char, 1 << 14> buffer;
  BufferSink sink(buffer);
  ASSERT_TRUE(write_fcl(*s, sink, error)) << error.message();
  auto via_fcl = make_system();
  ASSERT_TRUE(load_fcl(sink.view(), *via_fcl, error)) << error.message() << "\n" << sink.view();
  expect_same_system(*s, *via_fcl, false);
}

TEST(FisWriter, RefusesWhatFisCannotSay) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  const char* fcl = R"(FUNCTION_BLOCK f
VAR_INPUT x : REAL; y : REAL; END_VAR
VAR_OUTPUT z : REAL; END_VAR
FUZZIFY x RANGE := (0 .. 1); TERM a := Triangle 0 0.5 1; END_FUZZIFY
FUZZIFY y RANGE := (0 .. 1); TERM a := Triangle 0 0.5 1; END_FUZZIFY
DEFUZZIFY z RANGE := (0 .. 1); TERM a := Triangle 0 0.5 1; METHOD : COG; END_DEFUZZIFY
RULEBLOCK r RULE 1 : IF x IS a AND (y IS a OR x IS a) THEN z IS a; END_RULEBLOCK
END_FUNCTION_BLOCK)";
  ASSERT_TRUE(load_fcl(fcl, *s, error)) << error.message();
  std::array<char, 4096> buffer;
  BufferSink sink(buffer);
  EXPECT_FALSE(write_fis(*s, sink, error));
  EXPECT_EQ(error.message(),
            "rule 1 cannot be written to .fis: its condition is not a flat AND or OR list");
  s->outputs[0].sample_count = 1001;
  EXPECT_FALSE(write_fis(*s, sink, error));
  EXPECT_EQ(error.message(),
            "output 'z' cannot be written to .fis: MATLAB samples 101 points; RESOLUTION differs");
}

}  // namespace
}  // namespace stiffis::ruleformat
