#include "model_json.h"

#include <optional>

#include "lint/rule_view.h"

namespace stiffis::studio {

namespace {

std::vector<double> parameters_of(const fuzzy::System& system,
                                  const fuzzy::MembershipFunction& mf) {
  std::vector<double> values;
  if (mf.kind == fuzzy::MembershipKind::kPointList) {
    for (std::size_t p = mf.first_point; p < std::size_t{mf.first_point} + mf.point_count; ++p) {
      values.push_back(static_cast<double>(system.points[p].x));
      values.push_back(static_cast<double>(system.points[p].y));
    }
    return values;
  }
  for (std::size_t k = 0; k < parameter_count(mf); ++k) {
    values.push_back(static_cast<double>(mf.params[k]));
  }
  return values;
}

template <typename Variable>
void write_variable_head(const fuzzy::System& system, const Variable& v, JsonWriter& json) {
  json.key("name").value(v.name.view());
  json.key("min").value(static_cast<double>(v.range.min));
  json.key("max").value(static_cast<double>(v.range.max));
  json.key("line").value(static_cast<long long>(v.where.line));
  json.key("terms").begin_array();
  for (std::size_t t = 0; t < v.term_count; ++t) {
    const fuzzy::Term& term = v.terms[t];
    json.begin_object();
    json.key("name").value(term.name.view());
    json.key("shape").value(shape_name(term.mf.kind));
    json.key("params").numbers(parameters_of(system, term.mf));
    json.key("line").value(static_cast<long long>(term.where.line));
    json.key("column").value(static_cast<long long>(term.where.column));
    json.end_object();
  }
  json.end_array();
}

std::string_view defuzzifier_name(fuzzy::Defuzzifier d) {
  switch (d) {
    case fuzzy::Defuzzifier::kCentroid:
      return "centroid";
    case fuzzy::Defuzzifier::kCentroidExact:
      return "centroid-exact";
    case fuzzy::Defuzzifier::kBisector:
      return "bisector";
    case fuzzy::Defuzzifier::kMeanOfMaximum:
      return "mom";
    case fuzzy::Defuzzifier::kSmallestOfMaximum:
      return "som";
    case fuzzy::Defuzzifier::kLargestOfMaximum:
      return "lom";
    case fuzzy::Defuzzifier::kWeightedAverage:
      return "weighted-average";
  }
  return "?";
}

// The plain (un-negated, un-hedged) conclusion of `rule` on output `o`, or -1.
int plain_conclusion(const fuzzy::Rule& rule, std::size_t o) {
  for (std::size_t k = 0; k < rule.consequent_count; ++k) {
    const fuzzy::Consequent& c = rule.consequents[k];
    if (c.variable == o && !c.negated && c.hedge == fuzzy::Hedge::kNone) return c.term;
  }
  return -1;
}

}  // namespace

std::string_view shape_name(fuzzy::MembershipKind kind) {
  switch (kind) {
    case fuzzy::MembershipKind::kTriangle:
      return "triangle";
    case fuzzy::MembershipKind::kTrapezoid:
      return "trapezoid";
    case fuzzy::MembershipKind::kGaussian:
      return "gaussian";
    case fuzzy::MembershipKind::kGaussian2:
      return "gaussian2";
    case fuzzy::MembershipKind::kBell:
      return "bell";
    case fuzzy::MembershipKind::kSigmoid:
      return "sigmoid";
    case fuzzy::MembershipKind::kSingleton:
      return "singleton";
    case fuzzy::MembershipKind::kPointList:
      return "points";
  }
  return "?";
}

std::size_t parameter_count(const fuzzy::MembershipFunction& mf) {
  switch (mf.kind) {
    case fuzzy::MembershipKind::kTriangle:
    case fuzzy::MembershipKind::kBell:
      return 3;
    case fuzzy::MembershipKind::kTrapezoid:
    case fuzzy::MembershipKind::kGaussian2:
      return 4;
    case fuzzy::MembershipKind::kGaussian:
    case fuzzy::MembershipKind::kSigmoid:
      return 2;
    case fuzzy::MembershipKind::kSingleton:
      return 1;
    case fuzzy::MembershipKind::kPointList:
      return 2 * std::size_t{mf.point_count};
  }
  return 0;
}

bool is_grid(const fuzzy::System& system) {
  if (system.input_count == 0 || system.rule_count == 0) return false;
  std::size_t combinations = 1;
  for (std::size_t i = 0; i < system.input_count; ++i) combinations *= system.inputs[i].term_count;
  if (combinations != system.rule_count) return false;
  std::vector<bool> seen(combinations, false);
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const fuzzy::Rule& rule = system.rules[r];
    const std::optional<cli::Conjunction> c = cli::as_conjunction(system, rule);
    if (!c || rule.weight != 1 || rule.consequent_count != system.output_count) return false;
    std::size_t cell = 0;
    for (std::size_t i = 0; i < system.input_count; ++i) {
      if (c->term[i] == cli::kAnyTerm) return false;
      cell = cell * system.inputs[i].term_count + static_cast<std::size_t>(c->term[i]);
    }
    for (std::size_t o = 0; o < system.output_count; ++o) {
      if (plain_conclusion(rule, o) < 0) return false;
    }
    if (seen[cell]) return false;
    seen[cell] = true;
  }
  return true;  // as many distinct cells as combinations: every one is covered once
}

void write_model(const fuzzy::System& system, JsonWriter& json) {
  json.begin_object();
  json.key("name").value(system.name.view());
  json.key("inputs").begin_array();
  for (std::size_t i = 0; i < system.input_count; ++i) {
    json.begin_object();
    write_variable_head(system, system.inputs[i], json);
    json.end_object();
  }
  json.end_array();
  json.key("outputs").begin_array();
  for (std::size_t o = 0; o < system.output_count; ++o) {
    const fuzzy::OutputVariable& v = system.outputs[o];
    json.begin_object();
    write_variable_head(system, v, json);
    json.key("samples").value(static_cast<long long>(v.sample_count));
    json.key("defuzzifier").value(defuzzifier_name(v.defuzzifier));
    json.end_object();
  }
  json.end_array();
  json.key("rules").begin_array();
  for (std::size_t r = 0; r < system.rule_count; ++r) {
    const fuzzy::Rule& rule = system.rules[r];
    const std::optional<cli::Conjunction> c = cli::as_conjunction(system, rule);
    json.begin_object();
    json.key("index").value(static_cast<long long>(r));
    json.key("number").value(static_cast<long long>(cli::rule_label(system, r)));
    json.key("line").value(static_cast<long long>(rule.where.line));
    json.key("column").value(static_cast<long long>(rule.where.column));
    json.key("text").value(cli::rule_text(system, rule));
    json.key("inputs");
    if (c) {
      json.begin_array();
      for (const int t : c->term) json.value(static_cast<long long>(t));
      json.end_array();
    } else {
      json.null();  // not a plain conjunction: only the text describes it
    }
    json.key("output").value(static_cast<long long>(plain_conclusion(rule, 0)));
    json.key("outputs").begin_array();
    for (std::size_t o = 0; o < system.output_count; ++o) {
      json.value(static_cast<long long>(plain_conclusion(rule, o)));
    }
    json.end_array();
    json.key("weight").value(static_cast<double>(rule.weight));
    json.end_object();
  }
  json.end_array();
  const bool grid = is_grid(system);
  json.key("grid").begin_object().key("isGrid").value(grid).key("dims").begin_array();
  for (std::size_t i = 0; grid && i < system.input_count; ++i) {
    json.value(static_cast<long long>(system.inputs[i].term_count));
  }
  json.end_array().end_object();
  json.end_object();
}

}  // namespace stiffis::studio
