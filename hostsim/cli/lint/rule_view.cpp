#include "rule_view.h"

#include <stiffis/ruleformat/text.h>

#include <cstdio>

namespace stiffis::cli {

namespace {

std::string name_of(const fuzzy::Name& n) {
  return std::string(n.view());
}

// The FCL hedge and the blank before the term it shapes ("very "), or "" for none.
std::string hedged(fuzzy::Hedge h) {
  const std::string_view word = ruleformat::hedge_keyword(h);
  return word.empty() ? std::string() : std::string(word) + " ";
}

// An infix fragment and the precedence of its top operator (3 term/NOT, 2 AND, 1 OR).
struct Fragment {
  std::string text;
  int precedence = 3;
};

std::string wrap(const Fragment& f, int needed) {
  return f.precedence < needed ? "(" + f.text + ")" : f.text;
}

}  // namespace

std::optional<Conjunction> as_conjunction(const fuzzy::System& system, const fuzzy::Rule& rule) {
  Conjunction c;
  c.term.assign(system.input_count, kAnyTerm);
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const fuzzy::RuleToken& t = rule.tokens[k];
    if (t.kind == fuzzy::TokenKind::kAnd) continue;
    if (t.kind != fuzzy::TokenKind::kTerm || t.hedge != fuzzy::Hedge::kNone) return std::nullopt;
    if (t.variable >= system.input_count || c.term[t.variable] != kAnyTerm) return std::nullopt;
    c.term[t.variable] = t.term;
  }
  return c;
}

std::string antecedent_text(const fuzzy::System& system, const fuzzy::Rule& rule) {
  std::vector<Fragment> stack;
  for (std::size_t k = 0; k < rule.token_count; ++k) {
    const fuzzy::RuleToken& t = rule.tokens[k];
    switch (t.kind) {
      case fuzzy::TokenKind::kTerm: {
        const auto& in = system.inputs[t.variable];
        stack.push_back(
            {name_of(in.name) + " IS " + hedged(t.hedge) + name_of(in.terms[t.term].name), 3});
        break;
      }
      case fuzzy::TokenKind::kNot: {
        if (stack.empty()) return "?";
        Fragment& top = stack.back();
        const std::string is = " IS ";
        const std::size_t at = top.text.find(is);
        if (top.precedence == 3 && top.text.front() != '(' && top.text.rfind("NOT", 0) != 0 &&
            at != std::string::npos) {
          top.text.insert(at + is.size(), "NOT ");  // `x IS NOT t`, as FCL writes it
        } else {
          top = {"NOT (" + top.text + ")", 3};
        }
        break;
      }
      case fuzzy::TokenKind::kAnd:
      case fuzzy::TokenKind::kOr: {
        if (stack.size() < 2) return "?";
        const bool is_and = t.kind == fuzzy::TokenKind::kAnd;
        const int precedence = is_and ? 2 : 1;
        Fragment rhs = stack.back();
        stack.pop_back();
        Fragment lhs = stack.back();
        stack.pop_back();
        stack.push_back(
            {wrap(lhs, precedence) + (is_and ? " AND " : " OR ") + wrap(rhs, precedence + 1),
             precedence});
        break;
      }
    }
  }
  return stack.size() == 1 ? stack.back().text : "?";
}

std::string consequent_text(const fuzzy::System& system, const fuzzy::Rule& rule) {
  std::string s;
  for (std::size_t k = 0; k < rule.consequent_count; ++k) {
    const fuzzy::Consequent& c = rule.consequents[k];
    const auto& out = system.outputs[c.variable];
    if (!s.empty()) s += ", ";
    s += name_of(out.name) + " IS " + (c.negated ? "NOT " : "") + hedged(c.hedge) +
         name_of(out.terms[c.term].name);
  }
  if (rule.weight < 1) {
    char w[32];
    std::snprintf(w, sizeof w, " WITH %g", static_cast<double>(rule.weight));
    s += w;
  }
  return s;
}

std::string rule_text(const fuzzy::System& system, const fuzzy::Rule& rule) {
  return "IF " + antecedent_text(system, rule) + " THEN " + consequent_text(system, rule);
}

std::string conjunction_text(const fuzzy::System& system, const Conjunction& c) {
  std::string s;
  for (std::size_t i = 0; i < c.term.size(); ++i) {
    if (c.term[i] == kAnyTerm) continue;
    const auto& in = system.inputs[i];
    if (!s.empty()) s += " AND ";
    s += name_of(in.name) + " IS " + name_of(in.terms[static_cast<std::size_t>(c.term[i])].name);
  }
  return s.empty() ? "(any)" : s;
}

int rule_label(const fuzzy::System& system, std::size_t rule_index) {
  const int number = system.rules[rule_index].number;
  return number != 0 ? number : static_cast<int>(rule_index) + 1;
}

}  // namespace stiffis::cli
