#include "lint.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <optional>

#include "rule_view.h"
#include "term_shape.h"

namespace stiffis::cli {

namespace {

std::string name_of(const fuzzy::Name& n) {
  return std::string(n.view());
}

std::string quoted(const std::string& s) {
  return "'" + s + "'";
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string rule_ref(const fuzzy::System& s, std::size_t r) {
  return "rule " + std::to_string(rule_label(s, r)) + " (line " +
         std::to_string(s.rules[r].where.line) + ")";
}

bool same_tokens(const fuzzy::Rule& a, const fuzzy::Rule& b) {
  if (a.token_count != b.token_count) return false;
  for (std::size_t k = 0; k < a.token_count; ++k) {
    const auto& x = a.tokens[k];
    const auto& y = b.tokens[k];
    if (x.kind != y.kind) return false;
    if (x.kind == fuzzy::TokenKind::kTerm &&
        (x.variable != y.variable || x.term != y.term || x.hedge != y.hedge)) {
      return false;
    }
  }
  return true;
}

bool same_consequent(const fuzzy::Consequent& a, const fuzzy::Consequent& b) {
  return a.variable == b.variable && a.term == b.term && a.negated == b.negated &&
         a.hedge == b.hedge;
}

std::string consequent_phrase(const fuzzy::System& s, const fuzzy::Consequent& c) {
  return name_of(s.outputs[c.variable].name) + " IS " + (c.negated ? "NOT " : "") +
         name_of(s.outputs[c.variable].terms[c.term].name);
}

// The plain (un-negated, un-hedged) conclusion of rule `r` on output `o`, if any.
std::optional<int> plain_conclusion(const fuzzy::Rule& r, std::size_t o) {
  for (std::size_t k = 0; k < r.consequent_count; ++k) {
    const auto& c = r.consequents[k];
    if (c.variable == o && !c.negated && c.hedge == fuzzy::Hedge::kNone) return c.term;
  }
  return std::nullopt;
}

bool concludes_on(const fuzzy::Rule& r, std::size_t o) {
  for (std::size_t k = 0; k < r.consequent_count; ++k) {
    if (r.consequents[k].variable == o) return true;
  }
  return false;
}

// rank[t] = position of term t among the variable's terms ordered along the axis.
template <typename Variable>
std::vector<int> term_ranks(const fuzzy::System& s, const Variable& v) {
  std::vector<double> position(v.term_count);
  for (std::size_t t = 0; t < v.term_count; ++t) {
    position[t] = term_position(s, v.terms[t].mf, v.range);
  }
  std::vector<int> order(v.term_count);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return position[static_cast<std::size_t>(a)] < position[static_cast<std::size_t>(b)];
  });
  std::vector<int> rank(v.term_count);
  for (std::size_t k = 0; k < order.size(); ++k) {
    rank[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  }
  return rank;
}

void check_unused_terms(const fuzzy::System& s, std::vector<Finding>& out) {
  for (std::size_t i = 0; i < s.input_count; ++i) {
    const auto& in = s.inputs[i];
    std::vector<bool> used(in.term_count, false);
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      const auto& rule = s.rules[r];
      for (std::size_t k = 0; k < rule.token_count; ++k) {
        const auto& t = rule.tokens[k];
        if (t.kind == fuzzy::TokenKind::kTerm && t.variable == i) used[t.term] = true;
      }
    }
    for (std::size_t t = 0; t < in.term_count; ++t) {
      if (used[t]) continue;
      out.push_back({in.terms[t].where,
                     "term " + quoted(name_of(in.terms[t].name)) + " of input " +
                         quoted(name_of(in.name)) + " is used by no rule",
                     "unused-term",
                     {}});
    }
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    const auto& var = s.outputs[o];
    std::vector<bool> used(var.term_count, false);
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      const auto& rule = s.rules[r];
      for (std::size_t k = 0; k < rule.consequent_count; ++k) {
        if (rule.consequents[k].variable == o) used[rule.consequents[k].term] = true;
      }
    }
    for (std::size_t t = 0; t < var.term_count; ++t) {
      if (used[t]) continue;
      out.push_back({var.terms[t].where,
                     "term " + quoted(name_of(var.terms[t].name)) + " of output " +
                         quoted(name_of(var.name)) + " is concluded by no rule",
                     "unused-term",
                     {}});
    }
  }
}

void check_coverage(const fuzzy::System& s, const LintOptions& opt, std::vector<Finding>& out) {
  const int n = std::max(opt.coverage_samples, 2);
  for (std::size_t i = 0; i < s.input_count; ++i) {
    const auto& in = s.inputs[i];
    const double lo = static_cast<double>(in.range.min);
    const double hi = static_cast<double>(in.range.max);
    int hole_start = -1;
    double hole_peak = 0.0;
    for (int k = 0; k <= n; ++k) {
      bool uncovered = false;
      double best = 0.0;
      if (k < n) {
        const double x = lo + (hi - lo) * k / (n - 1);
        for (std::size_t t = 0; t < in.term_count; ++t) {
          best = std::max(best, membership_at(s, in.terms[t].mf, x));
        }
        uncovered = best < opt.coverage_threshold;
      }
      if (uncovered) {
        if (hole_start < 0) {
          hole_start = k;
          hole_peak = 0.0;
        }
        hole_peak = std::max(hole_peak, best);
      } else if (hole_start >= 0) {
        const double a = lo + (hi - lo) * hole_start / (n - 1);
        const double b = lo + (hi - lo) * (k - 1) / (n - 1);
        out.push_back({in.where,
                       "input " + quoted(name_of(in.name)) + ": every term's membership is below " +
                           number_text(opt.coverage_threshold) + " on [" + number_text(a) + ", " +
                           number_text(b) + "] (highest " + number_text(hole_peak) +
                           "); inputs there fire almost no rule",
                       "coverage-hole",
                       {}});
        hole_start = -1;
      }
    }
  }
}

void check_duplicates(const fuzzy::System& s, const std::vector<std::optional<Conjunction>>& conj,
                      std::vector<Finding>& out) {
  for (std::size_t b = 0; b < s.rule_count; ++b) {
    for (std::size_t a = 0; a < b; ++a) {
      const bool same_antecedent =
          conj[a] && conj[b] ? *conj[a] == *conj[b]
                             : !conj[a] && !conj[b] && same_tokens(s.rules[a], s.rules[b]);
      if (!same_antecedent) continue;
      const auto& ra = s.rules[a];
      const auto& rb = s.rules[b];
      // A contradiction: both conclude on an output, with different terms.
      bool reported = false;
      for (std::size_t i = 0; i < rb.consequent_count && !reported; ++i) {
        for (std::size_t j = 0; j < ra.consequent_count && !reported; ++j) {
          const auto& cb = rb.consequents[i];
          const auto& ca = ra.consequents[j];
          if (cb.variable != ca.variable || same_consequent(ca, cb)) continue;
          out.push_back({rb.where,
                         "rule " + std::to_string(rule_label(s, b)) + " contradicts " +
                             rule_ref(s, a) + ": same antecedent (" + antecedent_text(s, rb) +
                             ") but '" + consequent_phrase(s, cb) + "' instead of '" +
                             consequent_phrase(s, ca) + "'",
                         "contradiction",
                         {a, b}});
          reported = true;
        }
      }
      if (reported) continue;
      bool all_same = ra.consequent_count == rb.consequent_count;
      for (std::size_t i = 0; i < rb.consequent_count && all_same; ++i) {
        all_same = same_consequent(ra.consequents[i], rb.consequents[i]);
      }
      if (all_same) {
        out.push_back({rb.where,
                       "rule " + std::to_string(rule_label(s, b)) + " duplicates " +
                           rule_ref(s, a) + " (" + rule_text(s, rb) + ")",
                       "duplicate",
                       {a, b}});
      }
    }
  }
}

void check_missing(const fuzzy::System& s, const std::vector<std::optional<Conjunction>>& conj,
                   const LintOptions& opt, std::vector<Finding>& out) {
  for (std::size_t r = 0; r < s.rule_count; ++r) {
    if (!conj[r] && s.rules[r].weight > 0) return;  // not a grid rule base: nothing to enumerate
  }
  double combinations = 1;
  for (std::size_t i = 0; i < s.input_count; ++i) combinations *= s.inputs[i].term_count;
  constexpr double kMaxCombinations = 2e6;  // 9 terms x 6 inputs is 531441: always within
  if (s.input_count == 0 || combinations > kMaxCombinations) return;
  const fuzzy::SourceLocation where = s.block_count > 0 ? s.blocks[0].where : s.rules[0].where;
  for (std::size_t o = 0; o < s.output_count; ++o) {
    std::vector<std::size_t> relevant;
    for (std::size_t r = 0; r < s.rule_count; ++r) {
      if (s.rules[r].weight > 0 && concludes_on(s.rules[r], o)) relevant.push_back(r);
    }
    std::vector<int> combo(s.input_count, 0);
    std::size_t missing = 0;
    for (bool more = true; more;) {
      bool covered = false;
      for (std::size_t r : relevant) {
        const auto& term = conj[r]->term;
        bool match = true;
        for (std::size_t i = 0; i < combo.size() && match; ++i) {
          match = term[i] == kAnyTerm || term[i] == combo[i];
        }
        if (match) {
          covered = true;
          break;
        }
      }
      if (!covered) {
        if (missing < opt.max_missing_reported) {
          std::string text = "no rule covers " + conjunction_text(s, Conjunction{combo});
          if (s.output_count > 1) text += " for output " + quoted(name_of(s.outputs[o].name));
          out.push_back({where, text, "missing-combination", {}});
        }
        ++missing;
      }
      // Next combination, last input fastest (the order rule tables are written in).
      more = false;
      for (std::size_t i = combo.size(); i-- > 0;) {
        if (++combo[i] < s.inputs[i].term_count) {
          more = true;
          break;
        }
        combo[i] = 0;
      }
    }
    if (missing > opt.max_missing_reported) {
      out.push_back({where,
                     "... and " + std::to_string(missing - opt.max_missing_reported) +
                         " more uncovered combinations",
                     "missing-combination",
                     {}});
    }
  }
}

std::string direction(int step) {
  return step > 0 ? "rises" : step < 0 ? "falls" : "stays";
}

void check_trends(const fuzzy::System& s, const std::vector<std::optional<Conjunction>>& conj,
                  const LintOptions& opt, std::vector<Finding>& out) {
  if (opt.trends.empty()) return;
  std::vector<std::vector<int>> input_rank(s.input_count);
  for (std::size_t i = 0; i < s.input_count; ++i) input_rank[i] = term_ranks(s, s.inputs[i]);
  std::vector<std::vector<int>> output_rank(s.output_count);
  for (std::size_t o = 0; o < s.output_count; ++o) output_rank[o] = term_ranks(s, s.outputs[o]);

  for (std::size_t b = 0; b < s.rule_count; ++b) {
    for (std::size_t a = 0; a < b; ++a) {
      if (!conj[a] || !conj[b]) continue;
      const auto& ta = conj[a]->term;
      const auto& tb = conj[b]->term;
      int differing = -1;
      bool single = true;
      for (std::size_t i = 0; i < ta.size(); ++i) {
        if (ta[i] == tb[i]) continue;
        if (differing >= 0 || ta[i] == kAnyTerm || tb[i] == kAnyTerm) single = false;
        differing = static_cast<int>(i);
      }
      if (!single || differing < 0) continue;
      const auto v = static_cast<std::size_t>(differing);
      const int rank_a = input_rank[v][static_cast<std::size_t>(ta[v])];
      const int rank_b = input_rank[v][static_cast<std::size_t>(tb[v])];
      if (std::abs(rank_a - rank_b) != 1) continue;
      const std::size_t lower = rank_a < rank_b ? a : b;  // the rule with the lower input term
      const std::size_t upper = rank_a < rank_b ? b : a;
      for (const Trend& trend : opt.trends) {
        if (static_cast<std::size_t>(trend.input) != v) continue;
        const auto o = static_cast<std::size_t>(trend.output);
        const auto c_lower = plain_conclusion(s.rules[lower], o);
        const auto c_upper = plain_conclusion(s.rules[upper], o);
        if (!c_lower || !c_upper) continue;
        const int step = output_rank[o][static_cast<std::size_t>(*c_upper)] -
                         output_rank[o][static_cast<std::size_t>(*c_lower)];
        if (step * trend.sign >= 0) continue;
        const auto& in = s.inputs[v];
        const auto& var = s.outputs[o];
        const auto term_name = [](const auto& variable, int t) {
          return name_of(variable.terms[static_cast<std::size_t>(t)].name);
        };
        out.push_back({s.rules[b].where,
                       "rules " + std::to_string(rule_label(s, lower)) + " and " +
                           std::to_string(rule_label(s, upper)) + " (lines " +
                           std::to_string(s.rules[lower].where.line) + ", " +
                           std::to_string(s.rules[upper].where.line) + ") break " +
                           name_of(var.name) + ":" + (trend.sign > 0 ? "+" : "-") +
                           name_of(in.name) + ": " + name_of(in.name) + " " +
                           term_name(in, conj[lower]->term[v]) + " -> " +
                           term_name(in, conj[upper]->term[v]) + " but " + name_of(var.name) + " " +
                           direction(step) + " " + term_name(var, *c_lower) + " -> " +
                           term_name(var, *c_upper),
                       "trend",
                       {lower, upper}});
      }
    }
  }
}

bool is_sampled(fuzzy::Defuzzifier method) {
  return method != fuzzy::Defuzzifier::kCentroidExact &&
         method != fuzzy::Defuzzifier::kWeightedAverage;
}

// What the firmware refuses (cycle::bind_rules) and `check` only warns about: no rules, a
// DEFAULT outside its range; and output terms that can fall between the samples, where a fired
// rule gives the default (flagged zero-area by the engine).
void check_outputs(const fuzzy::System& s, std::vector<Finding>& out) {
  if (s.rule_count == 0) {
    out.push_back({{},
                   "the system has no rules: every output is its default (the firmware "
                   "refuses such a file)",
                   "no-rules",
                   {}});
  }
  for (std::size_t o = 0; o < s.output_count; ++o) {
    const auto& var = s.outputs[o];
    const double lo = static_cast<double>(var.range.min);
    const double hi = static_cast<double>(var.range.max);
    const double value = static_cast<double>(var.default_value);
    if (var.default_policy == fuzzy::DefaultPolicy::kValue && !(value >= lo && value <= hi)) {
      out.push_back({var.where,
                     "output " + quoted(name_of(var.name)) + ": DEFAULT " + number_text(value) +
                         " is outside its range [" + number_text(lo) + ", " + number_text(hi) +
                         "] (the firmware refuses such a file)",
                     "default-range",
                     {}});
    }
    if (!is_sampled(var.defuzzifier)) continue;
    const double cells = var.weighting == fuzzy::SampleWeighting::kMidpoint
                             ? static_cast<double>(var.sample_count)
                             : static_cast<double>(var.sample_count - 1);
    const double step = (hi - lo) / cells;
    for (std::size_t t = 0; t < var.term_count; ++t) {
      const double width = term_width(s, var.terms[t].mf);
      if (!(width < 2 * step)) continue;
      out.push_back({var.terms[t].where,
                     "term " + quoted(name_of(var.terms[t].name)) + " of output " +
                         quoted(name_of(var.name)) + " is " + number_text(width) +
                         " wide, narrower than two sample steps (" + number_text(2 * step) +
                         " with " + std::to_string(var.sample_count) +
                         " samples): it can fall between the samples, and a rule firing it then "
                         "gives the default (raise the sample count or use the exact centroid)",
                     "narrow-term",
                     {}});
    }
  }
}

bool by_position(const Finding& x, const Finding& y) {
  if (x.where.line != y.where.line) return x.where.line < y.where.line;
  return x.where.column < y.where.column;
}

}  // namespace

std::vector<Finding> lint(const fuzzy::System& system, const LintOptions& options) {
  std::vector<std::optional<Conjunction>> conj(system.rule_count);
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    conj[r] = as_conjunction(system, system.rules[r]);
  }
  std::vector<Finding> all;
  const auto run = [&](auto&& check) {
    std::vector<Finding> found;
    check(found);
    std::stable_sort(found.begin(), found.end(), by_position);
    all.insert(all.end(), found.begin(), found.end());
  };
  run([&](std::vector<Finding>& f) { check_unused_terms(system, f); });
  run([&](std::vector<Finding>& f) { check_coverage(system, options, f); });
  run([&](std::vector<Finding>& f) { check_duplicates(system, conj, f); });
  run([&](std::vector<Finding>& f) { check_missing(system, conj, options, f); });
  run([&](std::vector<Finding>& f) { check_trends(system, conj, options, f); });
  run([&](std::vector<Finding>& f) { check_outputs(system, f); });
  return all;
}

}  // namespace stiffis::cli
