#pragma once
// Builds small fuzzy::Systems in code for the CLI's in-process tests (no loader needed): the
// study's three-input system with any rule table, e.g. rules {{"LLL","high"}, ...}.

#include <string>
#include <utility>
#include <vector>

#include <stiffis/fuzzy/system.h>

namespace stiffis::test {

/// One row of a rule table: antecedent letters (L/M/H per input, '-' for "any") and output term.
struct RuleRow {
  std::string antecedent;  ///< e.g. "LMH"
  std::string consequent;  ///< "less", "moderate" or "high"
  int number = 0;          ///< RULE n (0: unnumbered)
};

/// The UR5e stability system of issue 2 (Gaussian inputs, triangle outputs) with `rows` as
/// rules; rule r is placed at line 100 + r, column 5; terms at line 10 * variable + term.
inline fuzzy::System ur5e_like(const std::vector<RuleRow>& rows) {
  fuzzy::System s;
  (void)s.name.assign("ur5e_stability");
  struct In {
    const char* name;
    double lo, hi, sigma;
  };
  const In ins[3] = {{"stiffness", 0, 1600, 271.78},
                     {"deformation", 0, 0.06, 0.010192},
                     {"damping", 0.027, 0.07, 0.0073042}};
  const char* terms[3] = {"low", "medium", "high"};
  s.input_count = 3;
  for (std::size_t i = 0; i < 3; ++i) {
    auto& v = s.inputs[i];
    (void)v.name.assign(ins[i].name);
    v.range = {ins[i].lo, ins[i].hi};
    v.term_count = 3;
    v.where = {static_cast<std::uint32_t>(10 * (i + 1)), 1};
    for (std::size_t t = 0; t < 3; ++t) {
      (void)v.terms[t].name.assign(terms[t]);
      v.terms[t].mf.kind = fuzzy::MembershipKind::kGaussian;
      v.terms[t].mf.params = {ins[i].lo + (ins[i].hi - ins[i].lo) * 0.5 * static_cast<double>(t),
                              ins[i].sigma, 0, 0};
      v.terms[t].where = {static_cast<std::uint32_t>(10 * (i + 1) + t + 1), 3};
    }
  }
  s.output_count = 1;
  auto& out = s.outputs[0];
  (void)out.name.assign("stability");
  out.range = {0.0361, 32.61};
  out.term_count = 3;
  out.where = {50, 1};
  const char* out_terms[3] = {"less", "moderate", "high"};
  const double tri[3][3] = {
      {-12.99346, 0.0361, 13.06566}, {3.29349, 16.32305, 29.35261}, {19.58044, 32.61, 45.63956}};
  for (std::size_t t = 0; t < 3; ++t) {
    (void)out.terms[t].name.assign(out_terms[t]);
    out.terms[t].mf.kind = fuzzy::MembershipKind::kTriangle;
    out.terms[t].mf.params = {tri[t][0], tri[t][1], tri[t][2], 0};
    out.terms[t].where = {static_cast<std::uint32_t>(51 + t), 3};
  }
  s.block_count = 1;
  (void)s.blocks[0].name.assign("rules");
  s.blocks[0].where = {99, 1};
  for (const RuleRow& row : rows) {
    auto& r = s.rules[s.rule_count];
    std::uint8_t count = 0;
    for (std::size_t i = 0; i < row.antecedent.size(); ++i) {
      const char c = row.antecedent[i];
      if (c == '-') continue;
      const std::uint8_t term = c == 'L' ? 0 : c == 'M' ? 1 : 2;
      r.tokens[r.token_count++] = {fuzzy::TokenKind::kTerm, static_cast<std::uint8_t>(i), term,
                                   fuzzy::Hedge::kNone};
      if (++count > 1) r.tokens[r.token_count++] = {fuzzy::TokenKind::kAnd, 0, 0, {}};
    }
    std::uint8_t t = 0;
    for (; t < 3; ++t) {
      if (out.terms[t].name.equals(row.consequent)) break;
    }
    r.consequents[0] = {0, t, false, fuzzy::Hedge::kNone};
    r.consequent_count = 1;
    r.number = static_cast<std::uint16_t>(row.number);
    r.where = {static_cast<std::uint32_t>(100 + s.rule_count), 5};
    ++s.rule_count;
  }
  return s;
}

/// The 27 rules of rules/ur5e_stability.fcl (issue 2, section 4), numbered 1..27.
inline std::vector<RuleRow> shipped_rules() {
  const char* table =
      "LLL high,LLM moderate,LLH less,LML high,LMM less,LMH less,LHL less,LHM less,LHH less,"
      "MLL high,MLM moderate,MLH moderate,MML high,MMM moderate,MMH moderate,MHL less,MHM less,"
      "MHH less,HLL high,HLM high,HLH moderate,HML high,HMM moderate,HMH moderate,HHL moderate,"
      "HHM less,HHH less";
  std::vector<RuleRow> rows;
  std::string all(table);
  std::size_t start = 0;
  int n = 1;
  while (start < all.size()) {
    std::size_t end = all.find(',', start);
    if (end == std::string::npos) end = all.size();
    const std::string item = all.substr(start, end - start);
    rows.push_back({item.substr(0, 3), item.substr(4), n++});
    start = end + 1;
  }
  return rows;
}

/// The 23 rules as the study printed them, with its numbering (rule 9 unnumbered in print).
inline std::vector<RuleRow> as_printed_rules() {
  return {{"LLL", "high", 1},      {"LLM", "moderate", 2},  {"LLH", "less", 3},
          {"LML", "high", 4},      {"LMM", "less", 5},      {"LMH", "less", 6},
          {"LHL", "less", 7},      {"LHM", "less", 8},      {"LHH", "less", 9},
          {"MLL", "high", 10},     {"MLM", "moderate", 11}, {"MLH", "moderate", 12},
          {"MML", "high", 13},     {"MMM", "moderate", 14}, {"MMH", "moderate", 15},
          {"MHL", "less", 16},     {"HMM", "moderate", 22}, {"HMH", "moderate", 23},
          {"HHL", "moderate", 24}, {"HHM", "less", 25},     {"HHH", "less", 26},
          {"MMM", "less", 27},     {"HML", "less", 28}};
}

}  // namespace stiffis::test
