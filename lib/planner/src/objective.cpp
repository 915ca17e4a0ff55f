#include <stiffis/planner/objective.h>

#include <cmath>

namespace stiffis::planner {

ObjectiveStatus objective_value(Objective objective, const stiffness::Output& kernel,
                                const StabilityEvaluator* evaluator, kinematics::Scalar& value) {
  switch (objective) {
    case Objective::kWorkingStiffness:
      value = kernel.working_stiffness_n_per_mm;
      return ObjectiveStatus::kOk;
    case Objective::kNormalStiffness:
      value = kernel.normal_stiffness_n_per_mm;
      return ObjectiveStatus::kOk;
    case Objective::kMinTranslationalStiffness:
      value = kernel.min_stiffness_n_per_mm;
      return ObjectiveStatus::kOk;
    case Objective::kStability: {
      if (evaluator == nullptr || evaluator->evaluate == nullptr) {
        return ObjectiveStatus::kNoEvaluator;
      }
      kinematics::Scalar stability = 0;
      if (!evaluator->evaluate(evaluator->context, kernel, stability) ||
          !std::isfinite(stability)) {
        return ObjectiveStatus::kEvaluationFailed;
      }
      value = stability;
      return ObjectiveStatus::kOk;
    }
  }
  return ObjectiveStatus::kNoEvaluator;
}

const char* to_string(Objective objective) {
  switch (objective) {
    case Objective::kWorkingStiffness:
      return "working stiffness";
    case Objective::kNormalStiffness:
      return "normal stiffness";
    case Objective::kMinTranslationalStiffness:
      return "minimum translational stiffness";
    case Objective::kStability:
      return "stability";
  }
  return "unknown objective";
}

const char* objective_unit(Objective objective) {
  return objective == Objective::kStability ? "" : "N/mm";
}

}  // namespace stiffis::planner
