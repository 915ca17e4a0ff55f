#include "rule_stability.h"

#include <array>
#include <stdexcept>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/text/bind_error.h>
#include "rule_file.h"

namespace stiffis::cli {

BoundRules bind_rule_file(const std::string& path, double damping_ratio) {
  RuleFile file = load_rule_file(path);
  BoundRules bound;
  bound.rules = std::make_unique<cycle::RuleSet>();
  bound.rules->system = *file.system;
  bound.damping_ratio = damping_ratio;
  // The shipped config's bindings (firmware/stiffis.conf).
  const cycle::Binding bindings[] = {{"stiffness", cycle::Quantity::kWorkingStiffness},
                                     {"deformation", cycle::Quantity::kDeformation},
                                     {"damping", cycle::Quantity::kDamping}};
  cycle::BindReport report;
  if (!cycle::bind_rules(bindings, "stability", *bound.rules, report)) {
    char message[256];
    (void)cycle::format_bind_error(report, bindings, "stability", *bound.rules, message,
                                   sizeof message);
    throw std::runtime_error(path + ": " + message +
                             " (stiffis plan binds stiffness, deformation and damping, and "
                             "maximises the output 'stability')");
  }
  return bound;
}

RuleStability::RuleStability(const BoundRules& rules)
    : rules_(rules), engine_(std::make_unique<fuzzy::Workspace>()) {
  fuzzy::reset(rules_.rules->system, *engine_);
}

planner::StabilityEvaluator RuleStability::evaluator() {
  return {&RuleStability::evaluate, this};
}

bool RuleStability::evaluate(void* context, const stiffness::Output& kernel,
                             kinematics::Scalar& stability) {
  auto* self = static_cast<RuleStability*>(context);
  const cycle::RuleSet& rules = *self->rules_.rules;
  std::array<fuzzy::Scalar, fuzzy::kMaxInputs> inputs{};
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> outputs{};
  for (std::size_t i = 0; i < rules.system.input_count; ++i) {
    inputs[i] = static_cast<fuzzy::Scalar>(
        cycle::quantity_value(rules.input_quantity[i], kernel, self->rules_.damping_ratio));
  }
  if (fuzzy::evaluate(
          rules.system, *self->engine_, std::span(inputs).first(rules.system.input_count),
          std::span(outputs).first(rules.system.output_count)) != fuzzy::EvalStatus::kOk) {
    return false;
  }
  stability = static_cast<kinematics::Scalar>(outputs[rules.stability_output]);
  return true;
}

}  // namespace stiffis::cli
