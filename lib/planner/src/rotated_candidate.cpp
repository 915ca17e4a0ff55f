#include "rotated_candidate.h"

#include <cmath>

namespace stiffis::planner::detail {

kinematics::Pose rotate_about_tool_axis(const kinematics::Pose& end_pose,
                                        kinematics::Scalar rotation_rad) {
  const kinematics::Scalar c = std::cos(rotation_rad);
  const kinematics::Scalar s = std::sin(rotation_rad);
  kinematics::Matrix3 rz;
  rz << c, -s, 0, s, c, 0, 0, 0, 1;
  return kinematics::Pose{end_pose.rotation * rz, end_pose.translation_m};
}

bool clear_of_singularities(const kinematics::SingularityReport& report,
                            const kinematics::SingularityThresholds& margin) {
  return std::abs(report.elbow_sin) >= margin.elbow_sin &&
         std::abs(report.wrist_sin) >= margin.wrist_sin &&
         std::abs(report.shoulder_radius_m) >= margin.shoulder_radius_m;
}

CandidateVerdict evaluate_candidate(const CandidateContext& context, const kinematics::Pose& target,
                                    std::uint8_t branch,
                                    const kinematics::JointVector& reference_rad,
                                    kinematics::JointVector& q_rad, kinematics::Scalar& value) {
  kinematics::IkSolution solution;
  if (kinematics::solve_ur_ik_branch(context.model->chain, target, branch, reference_rad,
                                     solution) != kinematics::IkStatus::kOk) {
    return CandidateVerdict::kNoIkSolution;
  }
  q_rad = solution.q_rad;
  const stiffness::Status status =
      stiffness::compute(*context.model, *context.workspace, q_rad, *context.output);
  if (status != stiffness::Status::kOk && status != stiffness::Status::kNearSingular) {
    return CandidateVerdict::kKernelRejected;
  }
  if (!clear_of_singularities(context.output->singularity, *context.margin)) {
    return CandidateVerdict::kNearSingular;
  }
  if (objective_value(context.objective, *context.output, context.evaluator, value) !=
      ObjectiveStatus::kOk) {
    return CandidateVerdict::kObjectiveFailed;
  }
  return CandidateVerdict::kFeasible;
}

}  // namespace stiffis::planner::detail
