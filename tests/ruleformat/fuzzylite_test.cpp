// Differential tests against fuzzylite 6.0: (1) fuzzylite's own FCL exporter output, with every
// shape it has, loads into ours with the same parameters (the spellings' orders); (2) the
// shipped system, read by fuzzylite's FisImporter from rules/ur5e_stability.fis and by our FCL
// reader from the .fcl, gives the same outputs over thousands of inputs when our engine samples
// the centroid as fuzzylite does (SampleWeighting::kMidpoint, resolution 100).
#include <fl/Headers.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/fis.h>
#include <stiffis/text/rule_writer.h>
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using test::make_system;
using test::read_source_file;

TEST(FuzzyliteFcl, ItsExportedShapesReadWithTheSameParameters) {
  auto engine = std::make_unique<fl::Engine>("shapes");
  auto* x = new fl::InputVariable("x", 0, 10);
  x->addTerm(new fl::Triangle("tri", 1, 2, 3));
  x->addTerm(new fl::Trapezoid("trap", 1, 2, 3, 4));
  x->addTerm(new fl::Gaussian("gau", 5, 0.7));
  x->addTerm(new fl::GaussianProduct("gp", 1, 0.2, 3, 0.4));
  x->addTerm(new fl::Bell("bell", 5, 2, 3));   // center, width, slope
  x->addTerm(new fl::Sigmoid("sig", 5, 1.5));  // inflection, slope
  x->addTerm(new fl::Discrete("disc", fl::Discrete::toPairs({0, 0, 1, 1, 2, 0})));
  engine->addInputVariable(x);
  auto* y = new fl::OutputVariable("y", 0, 1);
  y->addTerm(new fl::Triangle("a", 0, 0.5, 1));
  y->setDefuzzifier(new fl::Centroid(100));
  y->setAggregation(new fl::Maximum);
  y->setDefaultValue(fl::nan);
  engine->addOutputVariable(y);
  auto* rules = new fl::RuleBlock("rb");
  rules->setConjunction(new fl::Minimum);
  rules->setDisjunction(new fl::Maximum);
  rules->setImplication(new fl::Minimum);
  rules->addRule(fl::Rule::parse(
      "if x is tri and (x is not trap or x is very gau) then y is a with 0.5", engine.get()));
  engine->addRuleBlock(rules);
  fl::fuzzylite::setDecimals(6);
  const std::string text = fl::FclExporter().toString(engine.get());

  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(text, *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message() << "\n"
      << text;
  const auto& t = s->inputs[0].terms;
  EXPECT_EQ(t[2].mf.params[0], 5);    // Gaussian mean
  EXPECT_EQ(t[2].mf.params[1], 0.7);  // sigma
  EXPECT_EQ(t[3].mf.params[0], 1);
  EXPECT_EQ(t[3].mf.params[1], 0.2);
  EXPECT_EQ(t[3].mf.params[2], 3);
  EXPECT_EQ(t[3].mf.params[3], 0.4);
  EXPECT_EQ(t[4].mf.params[0], 2);    // Bell width
  EXPECT_EQ(t[4].mf.params[1], 3);    // slope
  EXPECT_EQ(t[4].mf.params[2], 5);    // centre
  EXPECT_EQ(t[5].mf.params[0], 1.5);  // Sigmoid slope
  EXPECT_EQ(t[5].mf.params[1], 5);    // inflection
  EXPECT_EQ(t[6].mf.kind, fuzzy::MembershipKind::kPointList);
  EXPECT_EQ(s->rules[0].weight, 0.5);
  // And they mean the same curves: memberships agree with fuzzylite's own terms.
  for (std::size_t i = 0; i < 7; ++i) {
    const fl::Term* theirs = x->getTerm(i);
    for (int k = 0; k <= 1000; ++k) {
      const double at = 0.01 * k;
      EXPECT_NEAR(fuzzy::membership(*s, t[i].mf, at), theirs->membership(at), 1e-12)
          << theirs->getName() << " at " << at;
    }
  }
}

TEST(FuzzyliteFis, ParameterOrdersMeanTheSameCurvesAsFuzzylitesFisImporter) {
  const char* text = R"([System]
Name='orders'
Type='mamdani'
NumInputs=1
NumOutputs=1
NumRules=1
AndMethod='min'
OrMethod='max'
ImpMethod='min'
AggMethod='max'
DefuzzMethod='centroid'

[Input1]
Name='x'
Range=[0 10]
NumMFs=7
MF1='tri':'trimf',[1 2.5 4]
MF2='trap':'trapmf',[1 2 6 8]
MF3='g':'gaussmf',[1.5 3]
MF4='g2':'gauss2mf',[1 2 0.5 4]
MF5='b':'gbellmf',[2 4 6]
MF6='s':'sigmf',[3 5]
MF7='p':'discretemf',[0 0 5 1 10 0]

[Output1]
Name='y'
Range=[0 1]
NumMFs=1
MF1='a':'trimf',[0 0.5 1]

[Rules]
1, 1 (1) : 1
)";
  std::unique_ptr<fl::Engine> engine(fl::FisImporter().fromString(text));
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fis(text, *s, error)) << error.message();
  const fl::InputVariable* x = engine->getInputVariable(0);
  ASSERT_EQ(x->numberOfTerms(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    for (int k = 0; k <= 1000; ++k) {
      const double at = 0.01 * k;
      EXPECT_NEAR(fuzzy::membership(*s, s->inputs[0].terms[i].mf, at),
                  x->getTerm(i)->membership(at), 1e-12)
          << x->getTerm(i)->getName() << " at " << at;
    }
  }
}

// The unit comment lines write_fis() adds (ruleformat/units.h) must not break fuzzylite's
// importer; MATLAB's readfis skips '%' lines by design.
TEST(FuzzyliteFis, UnitCommentLinesAreAcceptedByFisImporter) {
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fis(read_source_file("rules/ur5e_stability.fis"), *s, error));
  VariableUnits units;
  for (std::uint8_t i = 0; i < s->input_count; ++i) units.inputs[i] = "N/mm";
  units.outputs[0] = "1";
  static std::array<char, 1 << 16> buffer;
  BufferSink sink(buffer);
  ASSERT_TRUE(write_fis(*s, sink, error, units)) << error.message();
  const std::string text(sink.view());
  ASSERT_NE(text.find("\n% unit "), std::string::npos);
  std::unique_ptr<fl::Engine> engine;
  ASSERT_NO_THROW(engine.reset(fl::FisImporter().fromString(text))) << text;
  EXPECT_EQ(engine->numberOfInputVariables(), s->input_count);
  EXPECT_EQ(engine->getInputVariable(0)->numberOfTerms(), s->inputs[0].term_count);
}

TEST(FuzzyliteDifferential, ShippedSystemAgreesUnderFuzzylitesSampling) {
  fl::fuzzylite::setMachEps(0);  // fuzzylite's tolerance otherwise snaps near-equal values
  std::unique_ptr<fl::Engine> engine(
      fl::FisImporter().fromString(read_source_file("rules/ur5e_stability.fis")));
  ASSERT_NE(engine, nullptr);
  std::string status;
  ASSERT_TRUE(engine->isReady(&status)) << status;
  auto* centroid = dynamic_cast<fl::Centroid*>(engine->getOutputVariable(0)->getDefuzzifier());
  ASSERT_NE(centroid, nullptr);
  ASSERT_EQ(centroid->getResolution(), 100);

  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(read_source_file("rules/ur5e_stability.fcl"), *s, error)) << error.message();
  s->outputs[0].weighting = fuzzy::SampleWeighting::kMidpoint;
  s->outputs[0].sample_count = 100;
  ASSERT_TRUE(fuzzy::validate(*s, error)) << error.message();
  auto ws = std::make_unique<fuzzy::Workspace>();
  fuzzy::reset(*s, *ws);

  std::mt19937_64 random(61131);
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {  // readme-tests: shipped-file 20,000
    const std::array<double, 3> in{unit(random) * 1600, unit(random) * 0.06,
                                   0.027 + unit(random) * 0.043};
    for (int v = 0; v < 3; ++v)
      engine->getInputVariable(static_cast<std::size_t>(v))
          ->setValue(in[static_cast<std::size_t>(v)]);
    engine->process();
    const double theirs = engine->getOutputVariable(0)->getValue();
    std::array<double, 1> ours{};
    ASSERT_EQ(fuzzy::evaluate(*s, *ws, in, ours), fuzzy::EvalStatus::kOk);
    worst = std::max(worst, std::fabs(theirs - ours[0]));
    // Same sample points, same weights: only the order of floating-point additions differs.
    // readme-tests: shipped-file 1e-9
    ASSERT_NEAR(ours[0], theirs, 1e-9) << in[0] << " " << in[1] << " " << in[2];
  }
  char worst_text[32];
  std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
  RecordProperty("worst_abs_difference", worst_text);
}

// fuzzylite's own FCL dialect (ACCU in DEFUZZIFY, no ';' after rules, `is not`, hedges, mixed
// AND/OR with AND binding tighter, as fuzzylite's parser also does), read by both.
TEST(FuzzyliteDifferential, ItsFclDialectReadsToTheSameOutputs) {
  const std::string text = R"(FUNCTION_BLOCK dialect
VAR_INPUT
  a: REAL;
  b: REAL;
END_VAR
VAR_OUTPUT
  u: REAL;
  v: REAL;
END_VAR
FUZZIFY a
  RANGE := (0.000 .. 10.000);
  TERM lo := Gaussian 0.000 2.500;
  TERM mid := Bell 5.000 2.000 3.000;
  TERM hi := Sigmoid 7.000 1.500;
END_FUZZIFY
FUZZIFY b
  RANGE := (-1.000 .. 1.000);
  TERM neg := GaussianProduct -1.000 0.300 -0.500 0.400;
  TERM pos := Gaussian 1.000 0.600;
END_FUZZIFY
DEFUZZIFY u
  RANGE := (0.000 .. 1.000);
  TERM small := Triangle -0.500 0.000 0.500;
  TERM large := Trapezoid 0.300 0.700 1.000 1.500;
  METHOD : COG;
  ACCU : ASUM;
  DEFAULT := 0.500;
END_DEFUZZIFY
DEFUZZIFY v
  RANGE := (0.000 .. 4.000);
  TERM one := Triangle 0.000 1.000 2.000;
  TERM three := (2.000, 0.000) (3.000, 1.000) (4.000, 0.000);
  METHOD : COG;
  ACCU : ASUM;
  DEFAULT := 2.000;
END_DEFUZZIFY
RULEBLOCK mixed
  AND : PROD;
  OR : ASUM;
  ACT : PROD;
  RULE 1 : if a is lo or a is mid and b is not neg then u is small
  RULE 2 : if a is very hi and b is somewhat pos then u is large and v is three with 0.8
  RULE 3 : if (a is lo or a is hi) and b is neg then v is one with 0.6
  RULE 4 : if a is not mid then v is three
END_RULEBLOCK
END_FUNCTION_BLOCK
)";
  fl::fuzzylite::setMachEps(0);
  std::unique_ptr<fl::Engine> engine(fl::FclImporter().fromString(text));
  std::string status;
  ASSERT_TRUE(engine->isReady(&status)) << status;
  auto s = make_system();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(load_fcl(text, *s, error))
      << error.where.line << ":" << error.where.column << ": " << error.message();
  for (std::uint8_t o = 0; o < s->output_count; ++o) {
    s->outputs[o].weighting = fuzzy::SampleWeighting::kMidpoint;  // fuzzylite's Centroid(100)
    s->outputs[o].sample_count = 100;
  }
  ASSERT_TRUE(fuzzy::validate(*s, error)) << error.message();
  auto ws = std::make_unique<fuzzy::Workspace>();
  fuzzy::reset(*s, *ws);
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  std::array<double, 2> lowest{1e9, 1e9}, highest{-1e9, -1e9};
  for (int i = 0; i < 5000; ++i) {
    const std::array<double, 2> in{unit(random) * 10, -1 + 2 * unit(random)};
    engine->getInputVariable(0)->setValue(in[0]);
    engine->getInputVariable(1)->setValue(in[1]);
    engine->process();
    std::array<double, 2> ours{};
    ASSERT_EQ(fuzzy::evaluate(*s, *ws, in, ours), fuzzy::EvalStatus::kOk);
    ASSERT_NEAR(ours[0], engine->getOutputVariable(0)->getValue(), 1e-9) << in[0] << " " << in[1];
    ASSERT_NEAR(ours[1], engine->getOutputVariable(1)->getValue(), 1e-9) << in[0] << " " << in[1];
    for (std::size_t o = 0; o < 2; ++o) {
      lowest[o] = std::min(lowest[o], ours[o]);
      highest[o] = std::max(highest[o], ours[o]);
    }
  }
  // The inputs exercise the rules: both outputs move over a good part of their ranges.
  EXPECT_GT(highest[0] - lowest[0], 0.3);
  EXPECT_GT(highest[1] - lowest[1], 1.0);
}

}  // namespace
}  // namespace stiffis::ruleformat
