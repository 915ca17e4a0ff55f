// FCL writer: the layout of IEC 61131-7 (VAR, FUZZIFY, DEFUZZIFY, RULEBLOCK), fuzzylite's shape
// spellings, shortest round-trip numbers, and the stiffis extensions (COG_EXACT, RESOLUTION,
// WEIGHTING) where FCL has no word.
#include <stiffis/ruleformat/units.h>
#include <stiffis/text/rule_writer.h>

#include "fcl_spelling.h"
#include "rule_tree.h"
#include "writer_output.h"

namespace stiffis::ruleformat {
namespace {

using detail::RuleTree;
using detail::WriterOutput;

void write_shape(WriterOutput& out, const fuzzy::System& system,
                 const fuzzy::MembershipFunction& mf) {
  if (const auto* shape = detail::written_shape(detail::kFclShapes, mf.kind)) {
    out.put(shape->name);
    for (std::uint8_t i = 0; i < shape->arity; ++i) {
      out.put(" ");
      out.number(mf.params[shape->to_param[i]]);
    }
    return;
  }
  if (mf.kind == fuzzy::MembershipKind::kSingleton) {
    out.number(mf.params[0]);
    return;
  }
  // A point list, the one kind left.
  for (std::uint16_t i = 0; i < mf.point_count; ++i) {
    const std::size_t at = static_cast<std::size_t>(mf.first_point) + i;
    if (at >= system.points.size()) break;
    if (i != 0) out.put(" ");
    out.put("(");
    out.number(system.points[at].x);
    out.put(", ");
    out.number(system.points[at].y);
    out.put(")");
  }
}

template <class Variable>
void write_terms(WriterOutput& out, const fuzzy::System& system, const Variable& v) {
  out.put("  RANGE := (");
  out.number(v.range.min);
  out.put(" .. ");
  out.number(v.range.max);
  out.put(");\n");
  for (std::uint8_t t = 0; t < v.term_count; ++t) {
    out.put("  TERM ");
    out.put(v.terms[t].name);
    out.put(" := ");
    write_shape(out, system, v.terms[t].mf);
    out.put(";\n");
  }
}

// A hedge and the blank before the term it shapes; nothing for none.
void write_hedge(WriterOutput& out, fuzzy::Hedge hedge) {
  const std::string_view word = detail::written_spelling(detail::kFclHedges, hedge);
  if (word.empty()) return;
  out.put(word);
  out.put(" ");
}

void write_condition(WriterOutput& out, const fuzzy::System& system, const fuzzy::RuleToken& t,
                     bool negated) {
  const auto& input = system.inputs[t.variable];
  out.put(input.name);
  out.put(negated ? " IS NOT " : " IS ");
  write_hedge(out, t.hedge);
  out.put(input.terms[t.term].name);
}

// Infix with the parentheses the RPN needs to read back to the same token sequence.
void write_node(WriterOutput& out, const fuzzy::System& system, const fuzzy::Rule& rule,
                const RuleTree& tree, std::uint8_t node) {
  const fuzzy::RuleToken& t = rule.tokens[node];
  auto kind_of = [&](std::uint8_t i) { return rule.tokens[i].kind; };
  auto child = [&](std::uint8_t i, bool parens) {
    if (parens) out.put("(");
    write_node(out, system, rule, tree, i);
    if (parens) out.put(")");
  };
  switch (t.kind) {
    case fuzzy::TokenKind::kTerm:
      write_condition(out, system, t, false);
      break;
    case fuzzy::TokenKind::kNot:
      if (kind_of(tree.left[node]) == fuzzy::TokenKind::kTerm) {
        write_condition(out, system, rule.tokens[tree.left[node]], true);
      } else {
        out.put("NOT ");
        const auto k = kind_of(tree.left[node]);
        child(tree.left[node], k == fuzzy::TokenKind::kAnd || k == fuzzy::TokenKind::kOr);
      }
      break;
    case fuzzy::TokenKind::kAnd:
      child(tree.left[node], kind_of(tree.left[node]) == fuzzy::TokenKind::kOr);
      out.put(" AND ");
      child(tree.right[node], kind_of(tree.right[node]) == fuzzy::TokenKind::kOr ||
                                  kind_of(tree.right[node]) == fuzzy::TokenKind::kAnd);
      break;
    case fuzzy::TokenKind::kOr:
      child(tree.left[node], false);
      out.put(" OR ");
      child(tree.right[node], kind_of(tree.right[node]) == fuzzy::TokenKind::kOr);
      break;
  }
}

}  // namespace

bool write_fcl(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error) {
  return write_fcl(system, sink, error, VariableUnits{});
}

bool write_fcl(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error,
               const VariableUnits& units) {
  if (!fuzzy::validate(system, error) || !units_writable(system, units, error)) return false;
  WriterOutput out(sink);
  // On the declaration line, the form surface reads (hostsim/cli/plot/units.h).
  auto declaration_end = [&](std::string_view unit) {
    out.put(" : REAL;");
    if (!unit.empty()) {
      out.put(" (* unit: ");
      out.put(unit);
      out.put(" *)");
    }
    out.put("\n");
  };
  out.put("FUNCTION_BLOCK");
  if (system.name.length != 0) {
    out.put(" ");
    out.put(system.name);
  }
  out.put("\n\nVAR_INPUT\n");
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    out.put("  ");
    out.put(system.inputs[i].name);
    declaration_end(units.inputs[i]);
  }
  out.put("END_VAR\n\nVAR_OUTPUT\n");
  for (std::uint8_t i = 0; i < system.output_count; ++i) {
    out.put("  ");
    out.put(system.outputs[i].name);
    declaration_end(units.outputs[i]);
  }
  out.put("END_VAR\n");
  for (std::uint8_t i = 0; i < system.input_count; ++i) {
    out.put("\nFUZZIFY ");
    out.put(system.inputs[i].name);
    out.put("\n");
    write_terms(out, system, system.inputs[i]);
    out.put("END_FUZZIFY\n");
  }
  for (std::uint8_t i = 0; i < system.output_count; ++i) {
    const fuzzy::OutputVariable& v = system.outputs[i];
    out.put("\nDEFUZZIFY ");
    out.put(v.name);
    out.put("\n");
    write_terms(out, system, v);
    out.put("  METHOD : ");
    out.put(detail::written_spelling(detail::kFclMethod, v.defuzzifier));
    out.put(";\n");
    // Always written, even where the method ignores them, so that nothing is lost on a trip.
    out.put("  RESOLUTION := ");
    out.integer(v.sample_count);
    out.put(";\n  WEIGHTING := ");
    out.put(detail::written_spelling(detail::kFclWeighting, v.weighting));
    out.put(";\n");
    if (v.default_policy == fuzzy::DefaultPolicy::kValue) {
      out.put("  DEFAULT := ");
      out.number(v.default_value);
      out.put(";\n");
    } else if (v.default_policy == fuzzy::DefaultPolicy::kKeepLast) {
      out.put("  DEFAULT := NC;\n");
    }
    out.put("END_DEFUZZIFY\n");
  }
  for (std::uint8_t b = 0; b < system.block_count; ++b) {
    const fuzzy::RuleBlock& block = system.blocks[b];
    out.put("\nRULEBLOCK");
    if (block.name.length != 0) {
      out.put(" ");
      out.put(block.name);
    }
    out.put("\n  AND : ");
    out.put(detail::written_spelling(detail::kFclAnd, block.and_operator));
    out.put(";\n  OR : ");
    out.put(detail::written_spelling(detail::kFclOr, block.or_operator));
    out.put(";\n  ACT : ");
    out.put(detail::written_spelling(detail::kFclAct, block.implication));
    out.put(";\n  ACCU : ");
    out.put(detail::written_spelling(detail::kFclAccu, block.aggregation));
    out.put(";\n");
    for (std::uint16_t r = 0; r < system.rule_count; ++r) {
      const fuzzy::Rule& rule = system.rules[r];
      if (rule.block != b) continue;
      RuleTree tree;
      if (!detail::build_rule_tree(rule, tree)) {
        error.set(rule.where, "rule %u has a malformed antecedent", static_cast<unsigned>(r + 1));
        return false;
      }
      out.put("  RULE ");
      out.integer(rule.number != 0 ? rule.number : static_cast<unsigned>(r + 1));
      out.put(" : IF ");
      write_node(out, system, rule, tree, tree.root);
      out.put(" THEN ");
      for (std::uint8_t c = 0; c < rule.consequent_count; ++c) {
        const fuzzy::Consequent& k = rule.consequents[c];
        const auto& output = system.outputs[k.variable];
        if (c != 0) out.put(", ");
        out.put(output.name);
        out.put(k.negated ? " IS NOT " : " IS ");
        write_hedge(out, k.hedge);
        out.put(output.terms[k.term].name);
      }
      if (rule.weight != 1) {
        out.put(" WITH ");
        out.number(rule.weight);
      }
      out.put(";\n");
    }
    out.put("END_RULEBLOCK\n");
  }
  out.put("\nEND_FUNCTION_BLOCK\n");
  return out.finish(error);
}

}  // namespace stiffis::ruleformat
