#include <stiffis/planner/tool_axis_search.h>

#include <cmath>
#include <numbers>

#include "rotated_candidate.h"

namespace stiffis::planner {

namespace {

constexpr kinematics::Scalar kFullTurnRad = 2 * std::numbers::pi_v<kinematics::Scalar>;

SearchStatus search(const stiffness::Model& model, stiffness::Workspace& ws,
                    const kinematics::JointVector& q_now_rad,
                    const ToolAxisSearchSettings& settings, const StabilityEvaluator* evaluator,
                    ToolAxisAdvice& out) {
  if (!valid_tool_axis_settings(settings) || !model.chain.ur_structure) {
    return SearchStatus::kSettingsInvalid;
  }
  if (settings.objective == Objective::kStability &&
      (evaluator == nullptr || evaluator->evaluate == nullptr)) {
    return SearchStatus::kSettingsInvalid;
  }
  stiffness::Output kernel;
  const stiffness::Status now_status = stiffness::compute(model, ws, q_now_rad, kernel);
  if (now_status != stiffness::Status::kOk && now_status != stiffness::Status::kNearSingular) {
    return SearchStatus::kRejectedInput;
  }
  kinematics::Scalar objective_now = 0;
  if (objective_value(settings.objective, kernel, evaluator, objective_now) !=
      ObjectiveStatus::kOk) {
    return SearchStatus::kRejectedInput;  // the engine refused the current posture's inputs
  }
  const kinematics::Pose pose_now = kernel.pose;
  const std::uint8_t branch = kinematics::ur_ik_branch_of(model.chain, q_now_rad);

  ToolAxisAdvice advice;
  advice.objective_now = objective_now;
  advice.objective_best = objective_now;
  advice.q_best_rad = q_now_rad;
  const detail::CandidateContext context{
      &model, &ws, &kernel, settings.objective, evaluator, &model.settings.singularity};
  bool any_clear = false;
  for (std::uint16_t k = 0; k < settings.samples; ++k) {
    const kinematics::Scalar phi = tool_axis_sample_rad(settings, k);
    kinematics::JointVector q;
    kinematics::Scalar value = 0;
    const detail::CandidateVerdict verdict = detail::evaluate_candidate(
        context, detail::rotate_about_tool_axis(pose_now, phi), branch, q_now_rad, q, value);
    if (verdict == detail::CandidateVerdict::kNoIkSolution ||
        verdict == detail::CandidateVerdict::kKernelRejected) {
      continue;
    }
    ++advice.feasible;
    if (verdict == detail::CandidateVerdict::kNearSingular) {
      ++advice.near_singular;
      continue;
    }
    if (verdict != detail::CandidateVerdict::kFeasible) continue;
    any_clear = true;
    if (value > advice.objective_best + kMinRelativeGain * std::abs(advice.objective_best)) {
      advice.objective_best = value;
      advice.rotation_rad = phi;
      advice.q_best_rad = q;
    }
  }
  out = advice;
  return any_clear ? SearchStatus::kOk : SearchStatus::kNoFeasibleSample;
}

}  // namespace

bool valid_tool_axis_settings(const ToolAxisSearchSettings& settings) {
  return settings.samples >= 1 && settings.samples <= kMaxToolAxisSamples &&
         std::isfinite(settings.range_rad) && settings.range_rad >= 0 &&
         settings.range_rad <= kFullTurnRad;
}

kinematics::Scalar tool_axis_sample_rad(const ToolAxisSearchSettings& settings, std::uint16_t k) {
  const auto n = static_cast<kinematics::Scalar>(settings.samples);
  const auto index = static_cast<kinematics::Scalar>(k);
  if (settings.samples <= 1) return 0;
  if (settings.range_rad >= kFullTurnRad)
    return -std::numbers::pi_v<kinematics::Scalar> + index * kFullTurnRad / n;
  return -settings.range_rad / 2 + index * settings.range_rad / (n - 1);
}

SearchStatus search_tool_axis(const stiffness::Model& model, stiffness::Workspace& ws,
                              const kinematics::JointVector& q_now_rad,
                              const ToolAxisSearchSettings& settings, ToolAxisAdvice& out) {
  return search(model, ws, q_now_rad, settings, nullptr, out);
}

SearchStatus search_tool_axis(const stiffness::Model& model, stiffness::Workspace& ws,
                              const kinematics::JointVector& q_now_rad,
                              const ToolAxisSearchSettings& settings,
                              const StabilityEvaluator& evaluator, ToolAxisAdvice& out) {
  return search(model, ws, q_now_rad, settings, &evaluator, out);
}

const char* to_string(SearchStatus status) {
  switch (status) {
    case SearchStatus::kOk:
      return "ok";
    case SearchStatus::kRejectedInput:
      return "current posture rejected (not finite or outside the joint limits)";
    case SearchStatus::kNoFeasibleSample:
      return "no feasible sample (none solvable on the branch clear of singularities)";
    case SearchStatus::kSettingsInvalid:
      return "search settings invalid (samples, range, evaluator or a non-UR arm)";
  }
  return "unknown search status";
}

}  // namespace stiffis::planner
