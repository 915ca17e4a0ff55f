#pragma once
// Helpers for the ruleformat tests: read a repository file, compare Systems field by field.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include <stiffis/fuzzy/system.h>

namespace stiffis::ruleformat::test {

inline std::string read_source_file(const std::string& relative) {
  std::ifstream in(std::string(STIFFIS_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::unique_ptr<fuzzy::System> make_system() {
  return std::make_unique<fuzzy::System>();
}

/// Field-by-field equality of everything that affects evaluation, plus names and rule numbers.
/// Locations are not compared (the twins are different files); rule-block names optionally
/// (.fis has no place for them).
inline void expect_same_system(const fuzzy::System& a, const fuzzy::System& b,
                               bool compare_block_names = true) {
  EXPECT_EQ(a.name.view(), b.name.view());
  ASSERT_EQ(a.input_count, b.input_count);
  ASSERT_EQ(a.output_count, b.output_count);
  ASSERT_EQ(a.block_count, b.block_count);
  ASSERT_EQ(a.rule_count, b.rule_count);
  auto same_mf = [&](const fuzzy::MembershipFunction& x, const fuzzy::MembershipFunction& y) {
    EXPECT_EQ(x.kind, y.kind);
    if (x.kind == fuzzy::MembershipKind::kPointList) {
      ASSERT_EQ(x.point_count, y.point_count);
      for (std::uint16_t i = 0; i < x.point_count; ++i) {
        EXPECT_EQ(a.points[x.first_point + i].x, b.points[y.first_point + i].x);
        EXPECT_EQ(a.points[x.first_point + i].y, b.points[y.first_point + i].y);
      }
    } else {
      for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(x.params[i], y.params[i]) << "param " << i;
    }
  };
  auto same_terms = [&](const auto& x, const auto& y) {
    EXPECT_EQ(x.name.view(), y.name.view());
    EXPECT_EQ(x.range.min, y.range.min);
    EXPECT_EQ(x.range.max, y.range.max);
    ASSERT_EQ(x.term_count, y.term_count);
    for (std::uint8_t t = 0; t < x.term_count; ++t) {
      EXPECT_EQ(x.terms[t].name.view(), y.terms[t].name.view());
      same_mf(x.terms[t].mf, y.terms[t].mf);
    }
  };
  for (std::uint8_t i = 0; i < a.input_count; ++i) same_terms(a.inputs[i], b.inputs[i]);
  for (std::uint8_t o = 0; o < a.output_count; ++o) {
    const auto& x = a.outputs[o];
    const auto& y = b.outputs[o];
    same_terms(x, y);
    EXPECT_EQ(x.defuzzifier, y.defuzzifier);
    EXPECT_EQ(x.weighting, y.weighting);
    EXPECT_EQ(x.sample_count, y.sample_count);
    EXPECT_EQ(x.default_policy, y.default_policy);
    if (x.default_policy == fuzzy::DefaultPolicy::kValue) {
      EXPECT_EQ(x.default_value, y.default_value);
    }
  }
  for (std::uint8_t k = 0; k < a.block_count; ++k) {
    if (compare_block_names) {
      EXPECT_EQ(a.blocks[k].name.view(), b.blocks[k].name.view());
    }
    EXPECT_EQ(a.blocks[k].and_operator, b.blocks[k].and_operator);
    EXPECT_EQ(a.blocks[k].or_operator, b.blocks[k].or_operator);
    EXPECT_EQ(a.blocks[k].implication, b.blocks[k].implication);
    EXPECT_EQ(a.blocks[k].aggregation, b.blocks[k].aggregation);
  }
  for (std::uint16_t r = 0; r < a.rule_count; ++r) {
    const auto& x = a.rules[r];
    const auto& y = b.rules[r];
    EXPECT_EQ(x.number, y.number) << "rule " << r;
    EXPECT_EQ(x.block, y.block) << "rule " << r;
    EXPECT_EQ(x.weight, y.weight) << "rule " << r;
    ASSERT_EQ(x.token_count, y.token_count) << "rule " << r;
    for (std::uint8_t t = 0; t < x.token_count; ++t) {
      EXPECT_EQ(x.tokens[t].kind, y.tokens[t].kind) << "rule " << r << " token " << +t;
      if (x.tokens[t].kind == fuzzy::TokenKind::kTerm) {
        EXPECT_EQ(x.tokens[t].variable, y.tokens[t].variable);
        EXPECT_EQ(x.tokens[t].term, y.tokens[t].term);
        EXPECT_EQ(x.tokens[t].hedge, y.tokens[t].hedge);
      }
    }
    ASSERT_EQ(x.consequent_count, y.consequent_count);
    for (std::uint8_t c = 0; c < x.consequent_count; ++c) {
      EXPECT_EQ(x.consequents[c].variable, y.consequents[c].variable);
      EXPECT_EQ(x.consequents[c].term, y.consequents[c].term);
      EXPECT_EQ(x.consequents[c].negated, y.consequents[c].negated);
      EXPECT_EQ(x.consequents[c].hedge, y.consequents[c].hedge);
    }
  }
}

}  // namespace stiffis::ruleformat::test
