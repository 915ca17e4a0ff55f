// validate(): every refusal names the construct and where it is.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include <stiffis/fuzzy/system.h>
#include <stiffis/text/diagnostic.h>
#include "test_systems.h"

namespace stiffis::fuzzy {
namespace {

System shipped() {
  System s;
  test::build_shipped(s);
  return s;
}

// Expects validate() to fail with a message containing `needle` once stiffis::text has written
// its numbers in (as a host prints it), at `line` (0: don't care).
void expect_error(const System& s, const std::string& needle, std::uint32_t line = 0) {
  Diagnostic error;
  ASSERT_FALSE(validate(s, error)) << "expected: " << needle;
  text::render_numbers(error);
  EXPECT_NE(std::string(error.message()).find(needle), std::string::npos)
      << "message: " << error.message();
  if (line != 0) {
    EXPECT_EQ(error.where.line, line) << error.message();
  }
}

TEST(Validate, ShippedSystemIsValid) {
  Diagnostic error;
  EXPECT_TRUE(validate(shipped(), error)) << error.message();
}

TEST(Validate, Ranges) {
  System s = shipped();
  s.inputs[1].range = {0.06, 0.0};
  expect_error(
      s, "input 'deformation': range (0.059999999999999998 .. 0) must be finite with min < max",
      11);
  s = shipped();
  s.outputs[0].range.max = std::numeric_limits<Scalar>::infinity();
  expect_error(s, "output 'stability': range", 20);
}

// Issue 9 item 7: RANGE (-1e308 .. 1e308) overflowed its width (0 flagged "no rule fired") and
// (0 .. 1e308) gave inf with --exact. Ends and term locations are held to kMaxMagnitude, at and
// past the bound, for inputs and outputs and every shape; widths and slopes are not bounded.
TEST(Validate, RangesAndTermLocationsStayWithinTheStatedMagnitude) {
  System s = shipped();
  s.outputs[0].range = {-1e308, 1e308};
  expect_error(s,
               "output 'stability': range (-1e+308 .. 1e+308) "
               "goes beyond +-1e+12",
               20);
  s = shipped();
  s.outputs[0].range = {0, 1e308};
  expect_error(s, "goes beyond +-1e+12", 20);
  s = shipped();
  s.inputs[0].range.min = -1.000001e12;
  expect_error(s, "input 'stiffness': range", 10);
  s = shipped();
  s.outputs[0].range = {-kMaxMagnitude, kMaxMagnitude};
  Diagnostic error;
  EXPECT_TRUE(validate(s, error)) << error.message();
  struct Shape {
    MembershipKind kind;
    std::array<Scalar, 4> params;
    std::size_t location;  // 0-based index of the parameter set beyond the bound
  };
  const Shape shapes[] = {
      {MembershipKind::kTriangle, {-2e12, 0, 1, 0}, 0},
      {MembershipKind::kTrapezoid, {0, 1, 2, 3e12}, 3},
      {MembershipKind::kGaussian, {1e300, 1, 0, 0}, 0},
      {MembershipKind::kGaussian2, {0, 1, -1e13, 1}, 2},
      {MembershipKind::kBell, {1, 2, 1e200, 0}, 2},
      {MembershipKind::kSigmoid, {1, -1e20, 0, 0}, 1},
  };
  for (const Shape& shape : shapes) {
    s = shipped();
    s.inputs[0].terms[0].mf = {shape.kind, shape.params, 0, 0};
    expect_error(s, "parameter " + std::to_string(shape.location + 1) + " = ", 30);
  }
  // Widths, sigmas and slopes may be anything finite: their extremes only make terms 0 or 1.
  s = shipped();
  s.inputs[0].terms[0].mf = {MembershipKind::kGaussian, {0, 1e300, 0, 0}, 0, 0};
  s.inputs[0].terms[1].mf = {MembershipKind::kSigmoid, {1e300, 1, 0, 0}, 0, 0};
  s.inputs[0].terms[2].mf = {MembershipKind::kBell, {1e-300, 1e300, 1, 0}, 0, 0};
  EXPECT_TRUE(validate(s, error)) << error.message();
}

TEST(Validate, MembershipParameters) {
  System s = shipped();
  s.inputs[0].terms[1].mf.params[1] = 0;
  expect_error(s, "term 'medium' of input 'stiffness': gaussian sigma must be > 0, got 0", 31);
  s = shipped();
  s.outputs[0].terms[2].mf.params = {19, 32, 30, 0};
  expect_error(s, "term 'high' of output 'stability': triangle needs a <= b <= c", 32);
  s = shipped();
  s.outputs[0].terms[0].mf.params[0] = std::numeric_limits<Scalar>::quiet_NaN();
  expect_error(s, "parameter 1 is not finite");
  s = shipped();
  s.inputs[2].terms[0].mf = {MembershipKind::kTrapezoid, {0, 2, 1, 3}, 0, 0};
  expect_error(s, "trapezoid needs a <= b <= c <= d");
  s = shipped();
  s.inputs[2].terms[0].mf = {MembershipKind::kBell, {0, 2, 1, 0}, 0, 0};
  expect_error(s, "bell width and slope must be > 0");
  s = shipped();
  s.inputs[2].terms[0].mf = {MembershipKind::kSigmoid, {0, 2, 0, 0}, 0, 0};
  expect_error(s, "sigmoid slope must not be 0");
  s = shipped();
  s.inputs[2].terms[0].mf = {MembershipKind::kGaussian2, {0, 1, 2, -1}, 0, 0};
  expect_error(s, "two-sided gaussian sigmas must be > 0");
}

TEST(Validate, PointLists) {
  test::Builder b;
  const int x = b.input("x", 0, 10);
  b.points(false, x, "p", {{1, 0.2}, {3, 1.0}, {3, 0.4}});
  const int z = b.output("z", 0, 1);
  b.term(true, z, "t", MembershipKind::kTriangle, {0, 0.5, 1});
  b.block();
  Rule& r = b.rule();
  test::Builder::is(r, x, 0);
  test::Builder::then(r, z, 0);
  expect_error(b.get(), "point 3 has x = 3, not above the previous point's 3");
  b.get().points[2] = {4, 1.5};
  expect_error(b.get(), "point 3 (4, 1.5) needs x within +-1e12 and y in [0, 1]");
  b.get().points[2] = {4, 0.5};
  b.get().inputs[0].terms[0].mf.point_count = 5;
  expect_error(b.get(), "lie outside the point pool");
  b.get().inputs[0].terms[0].mf.point_count = 1;
  expect_error(b.get(), "point list needs at least 2 points");
  b.get().inputs[0].terms[0].mf.point_count = 3;
  Diagnostic ok;
  EXPECT_TRUE(validate(b.get(), ok)) << ok.message();
}

TEST(Validate, RulesIndexBoundsAndRpn) {
  System s = shipped();
  s.rules[4].tokens[0].term = 3;
  expect_error(s, "rule 5: input 'stiffness' has no term 3 (it has 3)", 104);
  s = shipped();
  s.rules[0].tokens[1].variable = 3;
  expect_error(s, "rule 1: antecedent 2 names input 3, but there are 3 inputs");
  s = shipped();
  s.rules[2].tokens[2].kind = TokenKind::kTerm;  // S D S P AND: three values left
  expect_error(s, "rule 3: antecedent leaves 3 values instead of 1 (missing AND/OR)");
  s = shipped();
  s.rules[2].tokens[1].kind = TokenKind::kAnd;  // AND with one operand
  expect_error(s, "rule 3: AND at token 2 has fewer than two operands");
  s = shipped();
  s.rules[2].tokens[0].kind = TokenKind::kNot;
  expect_error(s, "rule 3: NOT at token 1 has no operand");
  s = shipped();
  s.rules[7].consequents[0].term = 5;
  expect_error(s, "rule 8: output 'stability' has no term 5");
  s = shipped();
  s.rules[7].consequent_count = 0;
  expect_error(s, "rule 8: 0 conclusions");
  s = shipped();
  s.rules[26].weight = 1.5;
  expect_error(s, "rule 27: weight 1.5 is outside [0, 1]");
  s = shipped();
  s.rules[26].block = 1;
  expect_error(s, "rule 27: rule block 1 does not exist");
  s = shipped();
  s.rules[3].number = 0;  // unnumbered rules are named by position
  s.rules[3].weight = -0.5;
  expect_error(s, "rule 4: weight -0.5");
  s = shipped();
  s.rules[1].token_count = kMaxRuleTokens + 1;
  expect_error(
      s, "rule 2: antecedent has 13 tokens, outside [1, 12] (3 x STIFFIS_FUZZY_MAX_ANTECEDENTS)");
}

TEST(Validate, SampleCountsAndDefuzzifierTermKinds) {
  System s = shipped();
  s.outputs[0].sample_count = 1;
  expect_error(s,
               "output 'stability': 1 samples is outside [2, 10001] (STIFFIS_FUZZY_MAX_SAMPLES)");
  s.outputs[0].sample_count = 20000;
  expect_error(s, "20000 samples");
  s = shipped();
  s.outputs[0].defuzzifier = Defuzzifier::kWeightedAverage;
  expect_error(s, "term 'less' of output 'stability' is a triangle, but the weighted-average");
  s = shipped();
  s.outputs[0].terms[0].mf = {MembershipKind::kSingleton, {3, 0, 0, 0}, 0, 0};
  expect_error(s, "is a singleton, which has no area");
  s = shipped();
  s.outputs[0].default_policy = DefaultPolicy::kValue;
  s.outputs[0].default_value = std::numeric_limits<Scalar>::quiet_NaN();
  expect_error(s, "DEFAULT value is not finite");
}

TEST(Validate, AggregationMustAgreePerOutput) {
  System s = shipped();
  s.blocks[1] = s.blocks[0];
  s.blocks[1].name.assign("extra");
  s.blocks[1].aggregation = Aggregation::kBoundedSum;
  s.block_count = 2;
  s.rules[5].block = 1;
  expect_error(s,
               "rule blocks 'first' and 'extra' accumulate output 'stability' with different ACCU");
}

TEST(Validate, CountsAndNames) {
  System s = shipped();
  s.input_count = 0;
  expect_error(s, "system has 0 inputs, outside [1, 4] (STIFFIS_FUZZY_MAX_INPUTS)");
  s = shipped();
  s.inputs[2].name.assign("STIFFNESS");
  expect_error(s, "variable 'STIFFNESS' is declared twice");
  s = shipped();
  s.inputs[0].terms[2].name.assign("LOW");
  expect_error(s, "input 'stiffness' declares term 'LOW' twice");
  s = shipped();
  s.inputs[0].term_count = 0;
  expect_error(s, "input 'stiffness' has no terms");
}

// The core keeps a message's numbers as values behind '#' marks; the text target writes them in
// exactly as one vsnprintf of the whole message with "%.17g" / "%g" / "%.0f" would have, cut
// included. Compared with the C library's own vsnprintf, so the expectation is computed, not
// typed.
TEST(Validate, NumbersAreKeptAsValuesAndWrittenInAsPrintfWould) {
  System s = shipped();
  s.inputs[1].range = {0.06, 0.0};
  Diagnostic error;
  ASSERT_FALSE(validate(s, error));
  EXPECT_EQ(error.message(), "input 'deformation': range (# .. #) must be finite with min < max");
  ASSERT_EQ(error.number_count, 2u);
  EXPECT_EQ(error.numbers[0].value, 0.06);
  EXPECT_EQ(error.numbers[0].offset, 28u);
  EXPECT_EQ(error.numbers[1].offset, 33u);
  text::render_numbers(error);
  EXPECT_EQ(error.message(),
            "input 'deformation': range (0.059999999999999998 .. 0) must be finite with min < max");
  EXPECT_EQ(error.number_count, 0u);
  text::render_numbers(error);  // nothing left to write: unchanged
  EXPECT_EQ(error.message().substr(28, 20), "0.059999999999999998");

  // Around the cut at kMaxMessage: a '#' in a quoted text is not a mark, a mark whose number
  // crosses the cut or lies past it renders as printf's text does, for every filler length.
  for (int fill = 120; fill <= 200; ++fill) {
    const std::string pad(static_cast<std::size_t>(fill), 'x');
    Diagnostic d;
    d.set({1, 2}, {exact_number(0.1), general_number(1e12), whole_number(12345.0)},
          "a%s#b '%s' # c # end", pad.c_str(), "q#q");
    char want[600];
    std::snprintf(want, sizeof want, "a%s%.17gb '%s' %g c %.0f end", pad.c_str(), 0.1, "q#q", 1e12,
                  12345.0);
    std::string expected(want);
    if (expected.size() > Diagnostic::kMaxMessage) {
      expected = expected.substr(0, Diagnostic::kMaxMessage - 3) + "...";
    }
    text::render_numbers(d);
    EXPECT_EQ(d.message(), expected) << fill;
    EXPECT_EQ(d.where.column, 2u);
  }
}

TEST(Validate, DiagnosticTruncatesLongMessagesVisibly) {
  Diagnostic d;
  d.set({3, 4}, "%0300d", 7);
  EXPECT_EQ(d.length, Diagnostic::kMaxMessage);
  EXPECT_EQ(d.message().substr(d.length - 3), "...");
  EXPECT_EQ(d.where.line, 3u);
  Name n;
  EXPECT_FALSE(n.assign("a_name_that_is_far_too_long_for_it"));
  EXPECT_TRUE(n.assign("Stiffness"));
  EXPECT_TRUE(n.equals("STIFFNESS"));
  EXPECT_FALSE(n.equals("stiffnes"));
}

}  // namespace
}  // namespace stiffis::fuzzy
