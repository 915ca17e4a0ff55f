#pragma once
// The offline planner of a tool path: at every point choose the IK branch and the rotation about
// the tool axis so that the path's weakest point (max-min) or its mean objective is best, subject
// to joint limits, a distance from singularities, one branch for the whole path and a bound on
// the joint step between consecutive points. Solved exactly over the discretisation by dynamic
// programming over (point, branch, tool-axis sample).
//
//   std::vector<planner::PathCandidate> cells(points * planner::kPathBranches * samples);
//   for (i ...) planner::evaluate_path_point(model, ws, pose[i], phi, point_settings,
//                                            previous cells of i - 1 (empty for i = 0),
//                                            start_rad, cells of i);
//   planner::plan_path(cells, points, samples, plan_settings, predecessor, values, chosen, r);
//
// The candidate table is indexed by candidate_index(point, branch, sample). Each cell's angles
// are wrapped (by 2 pi) nearest the same branch and sample at the previous point, so a branch
// and sample followed along the path moves continuously; a 2 pi jump elsewhere is refused by the
// joint-step bound, never planned.
//
// With Aggregate::kWeakestPoint the plan maximises the smallest objective along the path and,
// among the plans that reach it, the sum (so the mean too): a first pass finds the max-min
// value m*, a second maximises the sum over cells with objective >= m*. kMean maximises the sum.
// Ties go to the lowest branch, then the lowest sample index (at every point, backwards).
//
// Cost: evaluate_path_point() is 8 x samples IK + kernel calls. plan_path() is
// O(points x 8 x samples^2) transition checks (two passes for kWeakestPoint), no kernel call.
// Memory: no heap; the caller owns every table (the CLI allocates them): candidates
// points x 8 x samples PathCandidate, predecessors points x 8 x samples uint16, values
// 2 x 8 x samples Scalar. Re-entrancy: pure functions of their arguments (evaluate_path_point
// writes its Workspace, and the evaluator's context). Errors: a PathStatus.

#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/planner/objective.h>
#include <stiffis/planner/tool_axis_search.h>

#include <cstddef>
#include <cstdint>
#include <span>

namespace stiffis::planner {

/// Branches per point: every IK branch of the UR structure.
inline constexpr std::size_t kPathBranches = kinematics::kMaxIkSolutions;
/// Most tool-axis samples per point (the predecessor table stores sample indices as uint16).
inline constexpr std::uint16_t kMaxPathSamples = kMaxToolAxisSamples;
/// Marks "no predecessor" in the predecessor table.
inline constexpr std::uint16_t kNoPredecessor = 0xFFFF;

/// One choice (branch, tool-axis sample) at one path point.
struct PathCandidate {
  kinematics::JointVector q_rad = kinematics::JointVector::Zero();  ///< posture, rad
  kinematics::Scalar objective = 0;  ///< the objective there (valid when feasible)
  bool feasible = false;  ///< IK solved within limits, clear of singularities, objective valid
};

/// Index of the cell (point, branch, sample) of a table with `samples` samples per branch.
[[nodiscard]] constexpr std::size_t candidate_index(std::size_t point, std::size_t branch,
                                                    std::size_t sample, std::size_t samples) {
  return (point * kPathBranches + branch) * samples + sample;
}

/// How one path point's candidates are scored.
struct PathPointSettings {
  Objective objective = Objective::kWorkingStiffness;  ///< what is maximised
  const StabilityEvaluator* evaluator = nullptr;       ///< required for kStability
  /// A candidate is feasible only with |sin q3| >= elbow_sin, |sin q5| >= wrist_sin and
  /// |shoulder radius| >= shoulder_radius_m (kinematics/ur_singularity.h); all 0 = no margin.
  kinematics::SingularityThresholds margin{};
};

/// What the path is judged by.
enum class Aggregate : std::uint8_t {
  kWeakestPoint,  ///< max-min: the smallest objective along the path (then the sum)
  kMean,          ///< the mean objective along the path
};

/// The dynamic programme's constraints and aggregate.
struct PathPlanSettings {
  Aggregate aggregate = Aggregate::kWeakestPoint;  ///< max-min or mean
  /// Largest change of any joint between consecutive points, rad (> 0, finite).
  kinematics::Scalar max_joint_step_rad = kinematics::Scalar(0.08726646259971647);  // 5 deg
};

/// The plan's branch and figures (the chosen sample per point goes to the caller's span).
struct PathPlanResult {
  std::uint8_t branch = 0;                ///< the one branch of the whole path, 0..7
  kinematics::Scalar objective_min = 0;   ///< smallest objective along the plan
  kinematics::Scalar objective_mean = 0;  ///< mean objective along the plan
};

/// Outcome of evaluate_path_point() and plan_path().
enum class PathStatus : std::uint8_t {
  kOk,               ///< tables / result written
  kSettingsInvalid,  ///< samples 0 or > kMaxPathSamples, a non-finite rotation, step <= 0 or
                     ///< not finite, kStability without an evaluator, a non-UR chain
  kStorageTooSmall,  ///< a span is shorter than the sizes above require
  kNoFeasiblePath,   ///< no branch has a path through feasible cells within the step bound
};

/// Fills the kPathBranches x tool_axis_rad.size() cells of one point (`out`, in
/// candidate_index order with point 0): for every branch and rotation phi, IK of
/// target * Rz(phi), angles nearest the same cell of `previous` when that one is feasible,
/// else nearest `reference_rad`; then kernel, margin and objective. `previous` is empty for the
/// first point, else the previous point's cells. 8 x samples IK + kernel calls, no heap.
[[nodiscard]] PathStatus evaluate_path_point(
    const stiffness::Model& model, stiffness::Workspace& ws, const kinematics::Pose& target,
    std::span<const kinematics::Scalar> tool_axis_rad, const PathPointSettings& settings,
    std::span<const PathCandidate> previous, const kinematics::JointVector& reference_rad,
    std::span<PathCandidate> out);

/// Predecessor cells plan_path() needs: points x kPathBranches x samples.
[[nodiscard]] constexpr std::size_t path_predecessor_cells(std::size_t points,
                                                           std::size_t samples) {
  return points * kPathBranches * samples;
}
/// Value cells plan_path() needs: 2 x kPathBranches x samples.
[[nodiscard]] constexpr std::size_t path_value_cells(std::size_t samples) {
  return 2 * kPathBranches * samples;
}

/// The exact optimum over the table (see the file comment). Writes the chosen sample of every
/// point to sample_of_point[0 .. points) and `result` on kOk only.
/// O(points x 8 x samples^2), no heap.
[[nodiscard]] PathStatus plan_path(std::span<const PathCandidate> candidates, std::size_t points,
                                   std::uint16_t samples, const PathPlanSettings& settings,
                                   std::span<std::uint16_t> predecessor,
                                   std::span<kinematics::Scalar> values,
                                   std::span<std::uint16_t> sample_of_point,
                                   PathPlanResult& result);

/// True when every joint of b differs from a by at most max_step_rad (the transition bound).
[[nodiscard]] bool within_joint_step(const kinematics::JointVector& a,
                                     const kinematics::JointVector& b,
                                     kinematics::Scalar max_step_rad);

/// The baseline's branch: of a point's kPathBranches cells (one sample each, at rotation 0), the
/// feasible one nearest `start_rad` (largest joint difference; ties to the lower branch). False
/// when none is feasible. O(8).
[[nodiscard]] bool nearest_branch(std::span<const PathCandidate> point_cells,
                                  const kinematics::JointVector& start_rad, std::uint8_t& branch);

/// English name of a status, e.g. "no feasible path".
[[nodiscard]] const char* to_string(PathStatus status);

}  // namespace stiffis::planner
