// .fis writer: MATLAB's layout. Refuses, with a message, what .fis cannot express.
#include <stiffis/ruleformat/units.h>
#include <stiffis/text/rule_writer.h>

#include "fcl_spelling.h"
#include "fis_spelling.h"
#include "rule_tree.h"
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
  for (const detail::HedgeCode& h : detail::kFisHedges) {
    if (h.hedge == hedge) out.put(h.suffix);
  }
}

bool write_mf(WriterOutput& out, const fuzzy::System& system, const fuzzy::Term& term,
              std::size_t index, fuzzy::Diagnostic& error) {
  out.put("MF");
  out.integer(static_cast<unsigned>(index + 1));
  out.put("='");
  out.put(term.name);
  out.put("':");
  if (const auto* mf = detail::written_shape(detail::kFisMfs, term.mf.kind)) {
    out.put("'");
    out.put(mf->name);
    out.put("',[");
    for (std::uint8_t i = 0; i < mf->arity; ++i) {
      if (i != 0) out.put(" ");
      out.number(term.mf.params[mf->to_param[i]]);
    }
    out.put("]\n");
    return true;
  }
  if (term.mf.kind == fuzzy::MembershipKind::kSingleton) {
    error.set(term.where, "term '%s' cannot be written to .fis: Mamdani .fis has no singletons",
              term.name.text.data());
    return false;
  }
  // A point list, the one kind left.
  out.put("'discretemf',[");
  for (std::uint16_t i = 0; i < term.mf.point_count; ++i) {
    const fuzzy::Point& point = system.points[(term.mf.first_point + i) % fuzzy::kMaxPoints];
    if (i != 0) out.put(" ");
    out.number(point.x);
    out.put(" ");
    out.number(point.y);
  }
  out.put("]\n");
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
    detail::WordList no_word;  // "COGS has no .fis name": a METHOD the .fis table lacks
    if (detail::written_spelling(detail::kFisDefuzz, v.defuzzifier).empty()) {
      no_word.append(detail::written_spelling(detail::kFclMethod, v.defuzzifier));
      no_word.append(" has no .fis name");
      problem = no_word.c_str();
    }
    if (v.sample_count != 101) problem = "MATLAB samples 101 points; RESOLUTION differs";
    if (v.weighting != fuzzy::SampleWeighting::kPoint) problem = ".fis has no WEIGHTING";
    if (v.default_policy != fuzzy::DefaultPolicy::kRangeMidpoint) problem = ".fis has no DEFAULT";
    if (problem != nullptr) {
      error.set(v.where, "output '%s' cannot be written to .fis: %s", v.name.text.data(), problem);
      return false;
    }
  }
  const fuzzy::RuleBlock& block = system.blocks[0];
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
  out.put(detail::written_spelling(detail::kFisAnd, block.and_operator));
  out.put("'\nOrMethod='");
  out.put(detail::written_spelling(detail::kFisOr, block.or_operator));
  out.put("'\nImpMethod='");
  out.put(detail::written_spelling(detail::kFisImp, block.implication));
  out.put("'\nAggMethod='");
  out.put(detail::written_spelling(detail::kFisAgg, block.aggregation));
  out.put("'\nDefuzzMethod='");
  out.put(detail::written_spelling(detail::kFisDefuzz, method));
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
