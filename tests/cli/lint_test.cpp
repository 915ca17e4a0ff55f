// The checks behind `stiffis check`, in-process over Systems built in code: each check finds what
// it should on a rule base made to have exactly that defect, and nothing on the shipped rules.
#include "lint/lint.h"

#include <gtest/gtest.h>

#include <cmath>

#include "args.h"
#include "lint/rule_view.h"
#include "lint/term_shape.h"
#include "lint/trend_spec.h"
#include "system_builder.h"

namespace cli = stiffis::cli;
namespace fuzzy = stiffis::fuzzy;
using stiffis::test::as_printed_rules;
using stiffis::test::shipped_rules;
using stiffis::test::ur5e_like;

namespace {

std::vector<std::string> lines(const std::vector<cli::Finding>& findings) {
  std::vector<std::string> out;
  for (const auto& f : findings) {
    std::string rules;  // the rule indices the finding names, as "{a,b}"
    for (std::size_t r : f.rules) rules.append(rules.empty() ? "{" : ",").append(std::to_string(r));
    if (!rules.empty()) rules.append("}");
    out.push_back(std::to_string(f.where.line) + ": " + f.message + " [" + f.check + "]" + rules);
  }
  return out;
}

cli::LintOptions study_trends(const fuzzy::System& s) {
  cli::LintOptions o;
  std::string error;
  EXPECT_TRUE(cli::parse_trends("stability:+stiffness,-deformation,-damping", s, o.trends, error));
  return o;
}

}  // namespace

TEST(Lint, ShippedRulesAreClean) {
  const auto s = ur5e_like(shipped_rules());
  EXPECT_TRUE(cli::lint(s, study_trends(s)).empty());
}

TEST(Lint, AsPrintedRulesShowExactlyTheKnownDefects) {
  const auto s = ur5e_like(as_printed_rules());
  // {a,b}: the rules' indices in file order; ur5e_like() puts rule index k on line 100 + k.
  const std::vector<std::string> expected = {
      "121: rule 27 contradicts rule 14 (line 113): same antecedent (stiffness IS medium AND "
      "deformation IS medium AND damping IS medium) but 'stability IS less' instead of "
      "'stability IS moderate' [contradiction]{13,21}",
      "99: no rule covers stiffness IS medium AND deformation IS high AND damping IS medium "
      "[missing-combination]",
      "99: no rule covers stiffness IS medium AND deformation IS high AND damping IS high "
      "[missing-combination]",
      "99: no rule covers stiffness IS high AND deformation IS low AND damping IS low "
      "[missing-combination]",
      "99: no rule covers stiffness IS high AND deformation IS low AND damping IS medium "
      "[missing-combination]",
      "99: no rule covers stiffness IS high AND deformation IS low AND damping IS high "
      "[missing-combination]",
      "121: rules 27 and 15 (lines 121, 114) break stability:-damping: damping medium -> high "
      "but stability rises less -> moderate [trend]{21,14}",
      "122: rules 13 and 28 (lines 112, 122) break stability:+stiffness: stiffness medium -> "
      "high but stability falls high -> less [trend]{12,22}",
      "122: rules 28 and 22 (lines 122, 116) break stability:-damping: damping low -> medium "
      "but stability rises less -> moderate [trend]{22,16}",
      "122: rules 28 and 24 (lines 122, 118) break stability:-deformation: deformation medium "
      "-> high but stability rises less -> moderate [trend]{22,18}",
  };
  EXPECT_EQ(lines(cli::lint(s, study_trends(s))), expected);
}

TEST(Lint, ExactDuplicateIsNotAContradiction) {
  auto rows = shipped_rules();
  rows.push_back({"LLL", "high", 28});
  const auto s = ur5e_like(rows);
  const auto found = lines(cli::lint(s, {}));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0],
            "127: rule 28 duplicates rule 1 (line 100) (IF stiffness IS low AND deformation IS "
            "low AND damping IS low THEN stability IS high) [duplicate]{0,27}");
}

TEST(Lint, WildcardRulesCoverTheirWholeSlice) {
  // "stiffness IS high -> high" covers the nine H** combinations; only L** and M** remain.
  auto s = ur5e_like({{"H--", "high", 1},
                      {"L--", "less", 2},
                      {"M-L", "high", 3},
                      {"MM-", "moderate", 4},
                      {"M--", "moderate", 5}});
  const auto missing = [](const fuzzy::System& sys) {
    std::vector<std::string> out;
    for (const auto& f : cli::lint(sys, {})) {
      if (f.check == "missing-combination") out.push_back(f.message);
    }
    return out;
  };
  EXPECT_TRUE(missing(s).empty());
  s = ur5e_like({{"H--", "high", 1}, {"L--", "less", 2}, {"M-L", "high", 3}});
  const auto found = missing(s);
  ASSERT_EQ(found.size(), 6u);  // M{L,M,H}{M,H}
  EXPECT_EQ(found[0],
            "no rule covers stiffness IS medium AND deformation IS low AND damping IS medium");
}

TEST(Lint, UnusedTermsNamed) {
  const auto s = ur5e_like({{"L--", "less", 1}, {"H--", "less", 2}, {"M--", "less", 3}});
  const auto found = lines(cli::lint(s, {}));
  ASSERT_EQ(found.size(), 8u);
  EXPECT_EQ(found[0], "21: term 'low' of input 'deformation' is used by no rule [unused-term]");
  EXPECT_EQ(found[7],
            "53: term 'high' of output 'stability' is concluded by no rule [unused-term]");
}

TEST(Lint, CoverageHoleBetweenNarrowTerms) {
  auto s = ur5e_like(shipped_rules());
  for (std::size_t t = 0; t < 3; ++t) s.inputs[0].terms[t].mf.params[1] = 100;  // sigma 100
  const auto found = lines(cli::lint(s, {}));
  ASSERT_EQ(found.size(), 2u);
  // exp(-d^2 / (2 * 100^2)) < 0.01 for d > 303.49: holes (303.5, 496.5) and (1103.5, 1296.5).
  EXPECT_EQ(found[0],
            "10: input 'stiffness': every term's membership is below 0.01 on [303.52, 496.48] "
            "(highest 0.00998951); inputs there fire almost no rule [coverage-hole]");
  EXPECT_EQ(found[1],
            "10: input 'stiffness': every term's membership is below 0.01 on [1103.52, 1296.48] "
            "(highest 0.00998951); inputs there fire almost no rule [coverage-hole]");
}

// Issue 9 item 5: a term narrower than the sample step gave "no rule fired" while its rule fired
// at strength 1; a rule base without rules, or a DEFAULT outside its range, loads but the
// firmware refuses it. `check` warns about each, at the construct.
TEST(Lint, NarrowOutputTermsNoRulesAndADefaultOutsideTheRangeAreWarned) {
  auto s = ur5e_like(shipped_rules());
  s.outputs[0].range = {0, 100};
  s.outputs[0].terms[0].mf.params = {10.2, 10.5, 10.8, 0};  // 0.6 wide, steps of 1
  s.outputs[0].terms[1].mf.params = {20, 21, 22, 0};        // exactly two steps: fine
  s.outputs[0].terms[2].mf.params = {50, 75, 100, 0};
  auto found = lines(cli::lint(s, {}));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0],
            "51: term 'less' of output 'stability' is 0.6 wide, narrower than two sample steps "
            "(2 with 101 samples): it can fall between the samples, and a rule firing it then "
            "gives the default (raise the sample count or use the exact centroid) [narrow-term]");
  // The midpoint weighting samples N cells, not N - 1 steps; the exact centroid has no samples.
  s.outputs[0].terms[0].mf.params = {10, 12, 13.95, 0};  // 51 samples: steps 2, cells 1.96
  s.outputs[0].terms[1].mf.params = {20, 22, 24, 0};
  s.outputs[0].sample_count = 51;
  EXPECT_EQ(lines(cli::lint(s, {})).size(), 1u);
  s.outputs[0].weighting = fuzzy::SampleWeighting::kMidpoint;
  EXPECT_TRUE(cli::lint(s, {}).empty());
  s.outputs[0].weighting = fuzzy::SampleWeighting::kPoint;
  s.outputs[0].defuzzifier = fuzzy::Defuzzifier::kCentroidExact;
  EXPECT_TRUE(cli::lint(s, {}).empty());

  s = ur5e_like(shipped_rules());
  s.outputs[0].default_policy = fuzzy::DefaultPolicy::kValue;
  s.outputs[0].default_value = 40;
  found = lines(cli::lint(s, {}));
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0],
            "50: output 'stability': DEFAULT 40 is outside its range [0.0361, 32.61] (the firmware "
            "refuses such a file) [default-range]");
  s.outputs[0].default_value = 32.61;
  EXPECT_TRUE(cli::lint(s, {}).empty());

  s = ur5e_like({});
  found = lines(cli::lint(s, {}));
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.back(),
            "0: the system has no rules: every output is its default (the firmware refuses such a "
            "file) [no-rules]");
}

TEST(Lint, RulesWithNotOrOrSkipTheGridChecks) {
  auto s = ur5e_like({{"L--", "less", 1}});
  auto& r = s.rules[0];
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kNot, 0, 0, {}};
  EXPECT_FALSE(cli::as_conjunction(s, r).has_value());
  EXPECT_EQ(cli::antecedent_text(s, r), "stiffness IS NOT low");
  const auto found = cli::lint(s, {});
  for (const auto& f : found) EXPECT_NE(f.check, "missing-combination") << f.message;
}

TEST(RuleView, InfixTextKeepsTheRpnStructure) {
  auto s = ur5e_like({{"LMH", "high", 7}});
  EXPECT_EQ(cli::rule_text(s, s.rules[0]),
            "IF stiffness IS low AND deformation IS medium AND damping IS high THEN stability IS "
            "high");
  auto& r = s.rules[0];  // a OR (b AND NOT c):  a b c NOT AND OR
  r.token_count = 0;
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kTerm, 0, 0, fuzzy::Hedge::kVery};
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kTerm, 1, 1, {}};
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kTerm, 2, 2, {}};
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kOr, 0, 0, {}};
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kNot, 0, 0, {}};
  r.tokens[r.token_count++] = {fuzzy::TokenKind::kAnd, 0, 0, {}};
  r.weight = 0.5;
  EXPECT_EQ(cli::rule_text(s, r),
            "IF stiffness IS very low AND NOT (deformation IS medium OR damping IS high) THEN "
            "stability IS high WITH 0.5");
  EXPECT_EQ(cli::rule_label(s, 0), 7);
}

TEST(TrendSpec, ParsesAndRejects) {
  const auto s = ur5e_like(shipped_rules());
  std::vector<cli::Trend> t;
  std::string error;
  ASSERT_TRUE(cli::parse_trends("Stability:+stiffness,-Damping", s, t, error)) << error;
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].input, 2);
  EXPECT_EQ(t[1].sign, -1);
  for (const char* bad : {"stability", "nope:+stiffness", "stability:stiffness", "stability:+nope",
                          "stability:", "stability:+stiffness,+stiffness"}) {
    error.clear();
    EXPECT_FALSE(cli::parse_trends(bad, s, t, error)) << bad;
    EXPECT_EQ(error.rfind(std::string("'").append(bad).append("': "), 0), 0u) << error;
    EXPECT_EQ(t.size(), 2u) << bad << ": a refused spec appends nothing";
  }
}

TEST(TermShape, OrdersTermsAlongTheAxis) {
  const auto s = ur5e_like(shipped_rules());
  const auto& out = s.outputs[0];
  EXPECT_LT(cli::term_position(s, out.terms[0].mf, out.range),
            cli::term_position(s, out.terms[1].mf, out.range));
  EXPECT_LT(cli::term_position(s, out.terms[1].mf, out.range),
            cli::term_position(s, out.terms[2].mf, out.range));
  EXPECT_DOUBLE_EQ(cli::membership_at(s, out.terms[1].mf, 16.32305), 1.0);
  EXPECT_DOUBLE_EQ(cli::membership_at(s, out.terms[1].mf, 3.29349), 0.0);
  EXPECT_NEAR(cli::membership_at(s, s.inputs[0].terms[1].mf, 800 + 271.78), std::exp(-0.5), 1e-15);
}
