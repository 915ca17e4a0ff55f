#pragma once
// A rule file's stability output as the planner's Objective::kStability: the rule file's inputs
// bound to kernel quantities as the shipped config binds them (stiffness = working stiffness,
// deformation = |dp|, damping = a fixed damping ratio), evaluated by the fuzzy engine. One
// RuleStability per thread (it owns its engine workspace). Host tool: heap and exceptions.

#include <memory>
#include <string>

#include <stiffis/cycle/rule_set.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/planner/objective.h>

namespace stiffis::cli {

/// Loaded, bound rules shared read-only by every thread's evaluator.
struct BoundRules {
  std::unique_ptr<cycle::RuleSet> rules;  ///< the bound System (tens of KB, on the heap)
  double damping_ratio = 0.05;            ///< what the damping input receives
};

/// Loads `path` and binds stiffness/deformation/damping; std::runtime_error (the rule file's
/// diagnostic, or the binding's message naming the input) when that fails.
[[nodiscard]] BoundRules bind_rule_file(const std::string& path, double damping_ratio);

/// The per-thread evaluation: an engine workspace reset for the rules.
class RuleStability {
 public:
  explicit RuleStability(const BoundRules& rules);
  /// The planner's view of it; valid while this object lives.
  [[nodiscard]] planner::StabilityEvaluator evaluator();

 private:
  static bool evaluate(void* context, const stiffness::Output& kernel,
                       kinematics::Scalar& stability);
  const BoundRules& rules_;
  std::unique_ptr<fuzzy::Workspace> engine_;
};

}  // namespace stiffis::cli
