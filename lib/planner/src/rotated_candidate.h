#pragma once
// The step the in-loop search and the path planner share: rotate an end pose about its own z
// axis, solve the IK on one branch, run the kernel there and score it. Private to lib/planner.

#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/planner/objective.h>

namespace stiffis::planner::detail {

/// Why a rotated candidate is or is not usable.
enum class CandidateVerdict : std::uint8_t {
  kFeasible,        ///< q and value written
  kNoIkSolution,    ///< the branch does not reach the pose within the joint limits
  kKernelRejected,  ///< the kernel refused the IK's angles (never expected: IK keeps limits)
  kNearSingular,    ///< a singularity factor is below its margin
  kObjectiveFailed  ///< the objective could not be evaluated (see ObjectiveStatus)
};

/// What one candidate evaluation needs besides the rotation.
struct CandidateContext {
  const stiffness::Model* model = nullptr;                    ///< kernel model (load included)
  stiffness::Workspace* workspace = nullptr;                  ///< kernel workspace (counters)
  stiffness::Output* output = nullptr;                        ///< scratch kernel output
  Objective objective = Objective::kWorkingStiffness;         ///< what is scored
  const StabilityEvaluator* evaluator = nullptr;              ///< for kStability
  const kinematics::SingularityThresholds* margin = nullptr;  ///< factors must be >= these
};

/// end_pose * Rz(rotation_rad): the end frame turned about its own z axis.
[[nodiscard]] kinematics::Pose rotate_about_tool_axis(const kinematics::Pose& end_pose,
                                                      kinematics::Scalar rotation_rad);

/// True when every singularity factor of `report` is at or above its margin.
[[nodiscard]] bool clear_of_singularities(const kinematics::SingularityReport& report,
                                          const kinematics::SingularityThresholds& margin);

/// IK of `target` on `branch` (angles nearest `reference_rad`), kernel, margin, objective.
/// Writes q_rad always on an IK solution, value only on kFeasible. O(1), no heap.
[[nodiscard]] CandidateVerdict evaluate_candidate(const CandidateContext& context,
                                                  const kinematics::Pose& target,
                                                  std::uint8_t branch,
                                                  const kinematics::JointVector& reference_rad,
                                                  kinematics::JointVector& q_rad,
                                                  kinematics::Scalar& value);

}  // namespace stiffis::planner::detail
