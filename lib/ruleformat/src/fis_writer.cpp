// .fis writer: MATLAB's layout. Refuses, with a message, what .fis cannot express.
#include <stiffis/ruleformat/fis.h>
#include "rule_tree.h"
#include <stiffis/ruleformat/units.h>
#include "writer_output.h"

namespace stiffis::ruleformat {
namespace {

using detail::WriterOutput;

/// Per-input code of a flat rule (0 = unused), or false with `error` set.
struct FlatRule {
  std::array<fuzzy::Scalar, fuzzy::kMaxInputs> unused{};
  std::array<std::uint8_t, fuzzy::kMaxInputs> term{};  // 1-based, 0 = don't care
  std::array<bool, fuzzy::kMaxInputs> negated{};
  std::array<fuzzy::Hedge, fuzzy::kMaxInputs> hedge{};
  bool is_or = false;
};

bool flatten(const fuzzy::System& system, const fuzzy::Rule& rule, std::size_t index,
             FlatRule& flat, fuzzy::Diagnostic& error) {
  bool saw_and = false;
  bool saw_or = false;
  std::size_t operands = 0;
  for (std::uint8_t i = 0; i < rule.token_count; ++i) {
    const fuzzy::RuleToken& t = rule.tokens[i];
    switch (t.kind) {
      case fuzzy::TokenKind::kTerm:
        if (t.variable >= system.input_count || flat.term[t.variable] != 0) {
          error.set(rule.where, "rule %zu cannot be written to .fis: input '%s' appears twice",
                    index + 1, system.inputs[t.variable % fuzzy::kMaxInputs].name.text.data());
          return false;
        }
        flat.term[t.variable] = static_cast<std::uint8_t>(t.term + 1);
        flat.hedge[t.variable] = t.hedge;
        ++operands;
        // A NOT may only follow a term directly (a negated condition, not a group).
        if (i + 1 < rule.token_count && rule.tokens[i + 1].kind == fuzzy::TokenKind::kNot) {
          flat.negated[t.variable] = true;
          ++i;
        }
        // Flat chains are t t OP t OP ...: an operator must follow every term but the first.
        if (operands >= 2) {
          if (i + 1 >= rule.token_count || (rule.tokens[i + 1].kind != fuzzy::TokenKind::kAnd &&
                                            rule.tokens[i + 1].kind != fuzzy::TokenKind::kOr)) {
            error.set(rule.where,
                      "rule %zu cannot be written to .fis: its condition is not a flat AND or OR "
                      "list",
                      index + 1);
            return false;
          }
        }
        break;
      case fuzzy::TokenKind::kAnd:
        saw_and = true;
        break;
      case fuzzy::TokenKind::kOr:
        saw_or = true;
        break;
      case fuzzy::TokenKind::kNot:
        error.set(rule.where, "rule %zu cannot be written to .fis: NOT applies to a group",
                  index + 1);
        return false;
    }
  }
  if (saw_and && saw_or) {
    error.set(rule.where, "rule %zu cannot be written to .fis: it mixes AND and OR", index + 1);
    return false;
  }
  flat.is_or = saw_or;
  return true;
}

void write_code(WriterOutput& out, std::uint8_t term, bool negated, fuzzy::Hedge hedge) {
  if (term == 0) {
    out.put("0");
    return;
  }
  if (negated) out.put("-");
  out.integer(term);
  switch (hedge) {
    case fuzzy::Hedge::kNone:
      break;
    case fuzzy::Hedge::kSomewhat:
      out.put(".05");
      break;
    case fuzzy::Hedge::kVery:
      out.put(".2");
      break;
    case fuzzy::Hedge::kExtremely:
      out.put(".3");
      break;
    case fuzzy::Hedge::kVeryVery:
      out.put(".4");
      break;
  }
}

bool write_mf(WriterOutput& out, const fuzzy::System& system, const fuzzy::Term& term,
              std::size_t index, fuzzy::Diagnostic& error) {
  const auto& p = term.mf.params;
  out.put("MF");
  out.integer(static_cast<unsigned>(index + 1));
  out.put("='");
  out.put(term.name);
  out.put("':");
  auto list = [&](const char* type, std::initializer_list<fuzzy::Scalar> values) {
    out.put("'");
    out.put(type);
    out.put("',[");
    bool first = true;
    for (const fuzzy::Scalar v : values) {
      if (!first) out.put(" ");
      first = false;
      out.number(v);
    }
    out.put("]\n");
  };
  switch (term.mf.kind) {
    case fuzzy::MembershipKind::kTriangle:
      list("trimf", {p[0], p[1], p[2]});
      break;
    case fuzzy::MembershipKind::kTrapezoid:
      list("trapmf", {p[0], p[1], p[2], p[3]});
      break;
    case fuzzy::MembershipKind::kGaussian:
      list("gaussmf", {p[1], p[0]});
      break;
    case fuzzy::MembershipKind::kGaussian2:
      list("gauss2mf", {p[1], p[0], p[3], p[2]});
      break;
    case fuzzy::MembershipKind::kBell:
      list("gbellmf", {p[0], p[1], p[2]});
      break;
    case fuzzy::MembershipKind::kSigmoid:
      list("sigmf", {p[0], p[1]});
      break;
    case fuzzy::MembershipKind::kPointList:
      out.put("'discretemf',[");
      for (std::uint16_t i = 0; i < term.mf.point_count; ++i) {
        const fuzzy::Point& point = system.points[(term.mf.first_point + i) % fuzzy::kMaxPoints];
        if (i != 0) out.put(" ");
        out.number(point.x);
        out.put(" ");
        out.number(point.y);
      }
      out.put("]\n");
      break;
    case fuzzy::MembershipKind::kSingleton:
      error.set(term.where, "term '%s' cannot be written to .fis: Mamdani .fis has no singletons",
                term.name.text.data());
      return false;
  }
  return true;
}

template <class Variable>
bool write_variable(WriterOutput& out, const fuzzy::System& system, const char* section,
                    std::size_t index, const Variable& v, std::string_view unit,
                    fuzzy::Diagnostic& error) {
  out.put("\n[");
  out.put(section);
  out.integer(static_cast<unsigned>(index + 1));
  out.put("]\nName='");
  out.put(v.name);
  out.put("'\n");
  if (!unit.empty()) {  // '%' in column 1: a comment line for MATLAB, fuzzylite and load_fis
    out.put("% unit ");
    out.put(v.name);
    out.put(": ");
    out.put(unit);
    out.put("\n");
  }
  out.put("Range=[");
  out.number(v.range.min);
  out.put(" ");
  out.number(v.range.max);
  out.put("]\nNumMFs=");
  out.integer(v.term_count);
  out.put("\n");
  for (std::uint8_t t = 0; t < v.term_count; ++t) {
    if (!write_mf(out, system, v.terms[t], t, error)) return false;
  }
  return true;
}

}  // namespace

bool write_fis(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error) {
  return write_fis(system, sink, error, VariableUnits{});
}

bool write_fis(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error,
               const VariableUnits& units) {
  if (!fuzzy::validate(system, error) || !units_writable(system, units, error)) return false;
  if (system.block_count != 1) {
    error.set(system.blocks[1].where, ".fis holds one rule block; this system has %u",
              static_cast<unsigned>(system.block_count));
    return false;
  }
  const fuzzy::Defuzzifier method = system.outputs[0].defuzzifier;
  for (std::uint8_t o = 0; o < system.output_count; ++o) {
    const fuzzy::OutputVariable& v = system.outputs[o];
    const char* problem = nullptr;
    if (v.defuzzifier != method) problem = "its METHOD differs from the first output's";
    if (v.defuzzifier == fuzzy::Defuzzifier::kWeightedAverage) problem = "COGS has no .fis name";
    if (v.defuzzifier == fuzzy::Defuzzifier::kCentroidExact) problem = "COG_EXACT has no .fis name";
    if (v.sample_count != 101) problem = "MATLAB samples 101 points; RESOLUTION differs";
    if (v.weighting != fuzzy::SampleWeighting::kPoint) problem = ".fis has no WEIGHTING";
    if (v.default_policy != fuzzy::DefaultPolicy::kRangeMidpoint) problem = ".fis has no DEFAULT";
    if (problem != nullptr) {
      error.set(v.where, "output '%s' cannot be written to .fis: %s", v.name.text.data(), problem);
      return false;
    }
  }
  const fuzzy::RuleBlock& block = system.blocks[0];
  static constexpr const char* kAnd[] = {"min", "prod", "bounded_difference"};
  static constexpr const char* kOr[] = {"max", "probor", "bounded_sum"};
  static constexpr const char* kImp[] = {"min", "prod"};
  static constexpr const char* kAgg[] = {"max", "bounded_sum", "normalized_sum", "probor"};
  static constexpr const char* kDefuzz[] = {"centroid", "centroid", "bisector", "mom",
                                            "som",      "lom",      "wtaver"};
  WriterOutput out(sink);
  out.put("[System]\nName='");
  out.put(system.name);
  out.put("'\nType='mamdani'\nVersion=2.0\nNumInputs=");
  out.integer(system.input_count);
  out.put("\nNumOutputs=");
  out.integer(system.output_count);
  out.put("\nNumRules=");
  out.integer(system.rule_count);
  out.put("\nAndMethod='");
  out.put(kAnd[static_cast<std::size_t>(block.and_operator)]);
  out.put("'\nOrMethod='");
  out.put(kOr[static_cast<std::size_t>(block.or_operator)]);
  out.put("'\nImpMethod='");
  out.put(kImp[static_cast<std::size_t>(block.implication)]);
  out.put("'\nAggMethod='");
  out.put(kAgg[static_cast<std::size_t>(block.aggregation)]);
  out.put("'\nDefuzzMethod='");
  out.put(kDefuzz[static_cast<std::size_t>(method)]);
  out.put("'\n");
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    if (!write_variable(out, system, "Input", i, system.inputs[i], units.inputs[i], error)) {
      return false;
    }
  }
  for (std::uint8_t o = 0; o < system.output_count; ++o) {
    if (!write_variable(out, system, "Output", o, system.outputs[o], units.outputs[o], error)) {
      return false;
    }
  }
  out.put("\n[Rules]\n");
  for (std::uint16_t r = 0; r < system.rule_count; ++r) {
    const fuzzy::Rule& rule = system.rules[r];
    FlatRule flat;
    if (!flatten(system, rule, r, flat, error)) return false;
    for (std::uint8_t i = 0; i < system.input_count; ++i) {
      if (i != 0) out.put(" ");
      write_code(out, flat.term[i], flat.negated[i], flat.hedge[i]);
    }
    out.put(", ");
    for (std::uint8_t o = 0; o < system.output_count; ++o) {
      const fuzzy::Consequent* found = nullptr;
      for (std::uint8_t c = 0; c < rule.consequent_count; ++c) {
        if (rule.consequents[c].variable == o) found = &rule.consequents[c];
      }
      if (o != 0) out.put(" ");
      if (found == nullptr) {
        out.put("0");
      } else {
        write_code(out, static_cast<std::uint8_t>(found->term + 1), found->negated, found->hedge);
      }
    }
    out.put(" (");
    out.number(rule.weight);
    out.put(") : ");
    out.put(flat.is_or ? "2" : "1");
    out.put("\n");
  }
  return out.finish(error);
}

}  // namespace stiffis::ruleformat
