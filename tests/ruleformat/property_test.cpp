// Property tests over random valid Systems: FCL and .fis writers and readers are inverse (the
// re-read System equals the original field by field), the writers are fixed points, and the FCL
// and .fis twins of a system evaluate bit-identically on random inputs.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <stiffis/fuzzy/engine.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/fis.h>
#include <stiffis/text/rule_writer.h>
#include "ruleformat_test_util.h"

namespace stiffis::ruleformat {
namespace {

using Random = std::mt19937_64;

// Names without std::string concatenation (GCC 12 raises a false -Wrestrict on it).
void set_name(fuzzy::Name& name, const char* prefix, unsigned index) {
  char text[16];
  std::snprintf(text, sizeof text, "%s%u", prefix, index);
  name.assign(text);
}

double uniform(Random& r, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(r);
}
std::size_t pick(Random& r, std::size_t n) {
  return std::uniform_int_distribution<std::size_t>(0, n - 1)(r);
}

template <class Variable>
void random_terms(Random& r, fuzzy::System& s, Variable& v, bool output) {
  const double lo = v.range.min;
  const double width = v.range.max - v.range.min;
  v.term_count = static_cast<std::uint8_t>(1 + pick(r, fuzzy::kMaxTermsPerVariable));
  for (std::uint8_t t = 0; t < v.term_count; ++t) {
    fuzzy::Term& term = v.terms[t];
    term = fuzzy::Term{};
    set_name(term.name, "t", t);
    auto& mf = term.mf;
    const double c = lo + uniform(r, 0, 1) * width;
    switch (pick(r, output ? 4 : 7)) {
      case 0: {
        mf.kind = fuzzy::MembershipKind::kTriangle;
        mf.params = {c - uniform(r, 0.05, 0.5) * width, c, c + uniform(r, 0.05, 0.5) * width, 0};
        break;
      }
      case 1: {
        mf.kind = fuzzy::MembershipKind::kTrapezoid;
        const double half = uniform(r, 0, 0.2) * width;
        mf.params = {c - half - uniform(r, 0.05, 0.3) * width, c - half, c + half,
                     c + half + uniform(r, 0.05, 0.3) * width};
        break;
      }
      case 2:
        mf.kind = fuzzy::MembershipKind::kGaussian;
        mf.params = {c, uniform(r, 0.05, 0.4) * width, 0, 0};
        break;
      case 3: {
        mf.kind = fuzzy::MembershipKind::kPointList;
        mf.first_point = s.point_count;
        const std::uint16_t n = static_cast<std::uint16_t>(2 + pick(r, 3));
        if (s.point_count + n > fuzzy::kMaxPoints) {
          mf.kind = fuzzy::MembershipKind::kGaussian;
          mf.params = {c, 0.2 * width, 0, 0};
          break;
        }
        double x = lo + uniform(r, 0, 0.3) * width;
        for (std::uint16_t i = 0; i < n; ++i) {
          s.points[s.point_count++] = {x, i == 1 ? 1.0 : uniform(r, 0, 1)};
          x += uniform(r, 0.05, 0.3) * width;
        }
        mf.point_count = n;
        break;
      }
      case 4:
        mf.kind = fuzzy::MembershipKind::kGaussian2;
        mf.params = {c - 0.1 * width, uniform(r, 0.05, 0.3) * width, c + 0.1 * width,
                     uniform(r, 0.05, 0.3) * width};
        break;
      case 5:
        mf.kind = fuzzy::MembershipKind::kBell;
        mf.params = {uniform(r, 0.05, 0.4) * width, uniform(r, 0.5, 4), c, 0};
        break;
      default:
        mf.kind = fuzzy::MembershipKind::kSigmoid;
        mf.params = {(pick(r, 2) ? 1 : -1) * uniform(r, 1, 20) / width, c, 0, 0};
        break;
    }
  }
}

// A random System that .fis can express when `flat` (flat AND/OR rules, one block, centroid
// over 101 points, no DEFAULT); otherwise any FCL construct.
void random_system(Random& r, fuzzy::System& s, bool flat) {
  s = fuzzy::System{};
  s.name.assign("random");
  s.input_count = static_cast<std::uint8_t>(1 + pick(r, fuzzy::kMaxInputs));
  s.output_count = static_cast<std::uint8_t>(1 + pick(r, fuzzy::kMaxOutputs));
  for (std::uint8_t i = 0; i < s.input_count; ++i) {
    auto& v = s.inputs[i];
    set_name(v.name, "in", i);
    v.range.min = uniform(r, -100, 100);
    v.range.max = v.range.min + uniform(r, 0.001, 1000);
    random_terms(r, s, v, false);
  }
  for (std::uint8_t o = 0; o < s.output_count; ++o) {
    auto& v = s.outputs[o];
    set_name(v.name, "out", o);
    v.range.min = uniform(r, -10, 10);
    v.range.max = v.range.min + uniform(r, 0.1, 50);
    random_terms(r, s, v, true);
    v.defuzzifier = flat ? fuzzy::Defuzzifier::kCentroid
                         : static_cast<fuzzy::Defuzzifier>(pick(r, 6));  // not COGS
    if (!flat) {
      v.sample_count = static_cast<std::uint32_t>(2 + pick(r, 500));
      v.weighting = static_cast<fuzzy::SampleWeighting>(pick(r, 3));
      v.default_policy = static_cast<fuzzy::DefaultPolicy>(pick(r, 3));
      v.default_value = v.range.min + uniform(r, 0, 1) * (v.range.max - v.range.min);
    }
  }
  if (flat) {
    for (std::uint8_t o = 1; o < s.output_count; ++o)
      s.outputs[o].defuzzifier = s.outputs[0].defuzzifier;
  }
  s.block_count = static_cast<std::uint8_t>(flat ? 1 : 1 + pick(r, fuzzy::kMaxRuleBlocks));
  const auto aggregation = static_cast<fuzzy::Aggregation>(pick(r, 4));
  for (std::uint8_t b = 0; b < s.block_count; ++b) {
    auto& block = s.blocks[b];
    set_name(block.name, "block", b);
    block.and_operator = static_cast<fuzzy::AndOperator>(pick(r, 3));
    block.or_operator = static_cast<fuzzy::OrOperator>(pick(r, 3));
    block.implication = static_cast<fuzzy::Implication>(pick(r, 2));
    block.aggregation = aggregation;  // validate(): blocks agree per output
  }
  s.rule_count = static_cast<std::uint16_t>(1 + pick(r, fuzzy::kMaxRules));
  for (std::uint16_t k = 0; k < s.rule_count; ++k) {
    fuzzy::Rule& rule = s.rules[k];
    rule = fuzzy::Rule{};
    rule.number = static_cast<std::uint16_t>(k + 1);
    rule.block = static_cast<std::uint8_t>(k * s.block_count / s.rule_count);  // grouped
    rule.weight = pick(r, 3) == 0 ? uniform(r, 0, 1) : 1.0;
    const auto connective = pick(r, 2) ? fuzzy::TokenKind::kAnd : fuzzy::TokenKind::kOr;
    std::size_t conditions = 0;
    for (std::uint8_t i = 0; i < s.input_count; ++i) {
      if (conditions >= fuzzy::kMaxAntecedentsPerRule || (conditions > 0 && pick(r, 2) == 0)) {
        continue;
      }
      fuzzy::RuleToken t{fuzzy::TokenKind::kTerm, i,
                         static_cast<std::uint8_t>(pick(r, s.inputs[i].term_count)),
                         static_cast<fuzzy::Hedge>(pick(r, 5))};
      rule.tokens[rule.token_count++] = t;
      if (pick(r, 4) == 0) rule.tokens[rule.token_count++] = {fuzzy::TokenKind::kNot, 0, 0, {}};
      if (conditions > 0) {
        const auto kind =
            flat ? connective : (pick(r, 2) ? fuzzy::TokenKind::kAnd : fuzzy::TokenKind::kOr);
        rule.tokens[rule.token_count++] = {kind, 0, 0, {}};
      }
      ++conditions;
    }
    if (!flat && pick(r, 5) == 0)
      rule.tokens[rule.token_count++] = {fuzzy::TokenKind::kNot, 0, 0, {}};
    for (std::uint8_t o = 0; o < s.output_count; ++o) {
      if (rule.consequent_count > 0 && pick(r, 2) == 0) continue;
      auto& c = rule.consequents[rule.consequent_count++];
      c.variable = o;
      c.term = static_cast<std::uint8_t>(pick(r, s.outputs[o].term_count));
      c.negated = pick(r, 5) == 0;
      c.hedge = static_cast<fuzzy::Hedge>(pick(r, 5));
    }
  }
}

std::array<char, 1 << 17> text_a;
std::array<char, 1 << 17> text_b;

TEST(RuleFormatProperty, RandomSystemsSurviveBothFormatsAndTheTwinsAgree) {
  Random random(20261213);
  auto original = std::make_unique<fuzzy::System>();
  auto via_fcl = std::make_unique<fuzzy::System>();
  auto via_fis = std::make_unique<fuzzy::System>();
  auto ws_a = std::make_unique<fuzzy::Workspace>();
  auto ws_b = std::make_unique<fuzzy::Workspace>();
  fuzzy::Diagnostic error;
  int tested = 0;
  for (int n = 0; n < 400; ++n) {  // readme-tests: rule-file 400
    const bool flat = n % 2 == 0;
    random_system(random, *original, flat);
    ASSERT_TRUE(fuzzy::validate(*original, error)) << "generator: " << error.message();

    BufferSink fcl(text_a);
    ASSERT_TRUE(write_fcl(*original, fcl, error)) << error.message();
    ASSERT_TRUE(load_fcl(fcl.view(), *via_fcl, error))
        << error.where.line << ":" << error.where.column << ": " << error.message() << "\n"
        << fcl.view();
    test::expect_same_system(*original, *via_fcl);
    BufferSink fcl_again(text_b);
    ASSERT_TRUE(write_fcl(*via_fcl, fcl_again, error));
    ASSERT_EQ(fcl.view(), fcl_again.view());
    if (!flat) continue;

    BufferSink fis(text_b);
    ASSERT_TRUE(write_fis(*original, fis, error)) << error.message();
    ASSERT_TRUE(load_fis(fis.view(), *via_fis, error))
        << error.where.line << ":" << error.where.column << ": " << error.message() << "\n"
        << fis.view();
    test::expect_same_system(*original, *via_fis, /*compare_block_names=*/false);

    fuzzy::reset(*via_fcl, *ws_a);
    fuzzy::reset(*via_fis, *ws_b);
    for (int k = 0; k < 50; ++k) {
      std::array<double, fuzzy::kMaxInputs> in{};
      for (std::uint8_t i = 0; i < original->input_count; ++i) {
        in[i] = uniform(random, original->inputs[i].range.min, original->inputs[i].range.max);
      }
      std::array<double, fuzzy::kMaxOutputs> a{}, b{};
      const std::span<const double> inputs(in.data(), original->input_count);
      ASSERT_EQ(fuzzy::evaluate(*via_fcl, *ws_a, inputs, a), fuzzy::EvalStatus::kOk);
      ASSERT_EQ(fuzzy::evaluate(*via_fis, *ws_b, inputs, b), fuzzy::EvalStatus::kOk);
      for (std::uint8_t o = 0; o < original->output_count; ++o) ASSERT_EQ(a[o], b[o]);
    }
    ++tested;
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(tested, 200);
}

}  // namespace
}  // namespace stiffis::ruleformat
