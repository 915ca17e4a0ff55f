#pragma once
// The in-loop search: at the current TCP, which rotation about the tool axis (the end frame's z,
// the one free degree of freedom of a spindle or polishing head) makes the arm stiffest, without
// leaving the current IK branch.
//
//   planner::ToolAxisSearchSettings settings;  // 36 samples over a full turn
//   planner::ToolAxisAdvice advice;
//   if (search_tool_axis(model, ws, q_rad, settings, advice) == SearchStatus::kOk)
//     ...publish advice.rotation_rad, advice.objective_best - advice.objective_now...
//
// Samples: rotation 0 (the current posture, evaluated directly from q_now) plus `samples`
// rotations phi_k evenly over [-range/2, +range/2]: with range = 2 pi (a full turn, whose ends
// are the same rotation) phi_k = -pi + k 2pi/N, k = 0..N-1; otherwise both ends are included,
// phi_k = -range/2 + k range/(N-1) (N = 1: phi = 0). Each sample is solved with
// kinematics::solve_ur_ik_branch() on ur_ik_branch_of(q_now), angles nearest q_now, and scored
// by the kernel. A sample near a singularity by the model's thresholds
// (model.settings.singularity) is feasible but never advised. Starting from the current
// posture, a sample becomes the best only when its objective exceeds the best so far by more
// than kMinRelativeGain (relative), so the advice is rotation 0 unless a sample is really
// better: rounding-level differences (a flange end frame, where every rotation about the tool
// axis is the same arm posture) do not move it.
//
// Cost: (samples + 1) kernel calls and `samples` IK calls, fixed for given settings; no
// iteration, no data-dependent loop. Memory: no heap; a stiffness::Output on the stack.
// Re-entrancy: reads `model` only; writes `ws` (its counters count every evaluation, and its
// frames end as the last sample's: give the search a Workspace of its own if the cycle reads
// them) and `out`. Errors: a SearchStatus; `out` is untouched on kRejectedInput and
// kSettingsInvalid.

#include <stiffis/kinematics/precision.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/planner/objective.h>

#include <cstdint>
#include <numbers>

namespace stiffis::planner {

/// Most samples one search may take (0.5 deg steps over a full turn).
inline constexpr std::uint16_t kMaxToolAxisSamples = 720;

/// Smallest relative gain over the best so far that makes a sample the best (far above the
/// kernel's rounding, ~1e-13 in double, far below any gain worth a motion): precision.h.
inline constexpr kinematics::Scalar kMinRelativeGain = kinematics::precision::kMinRelativeGain;

/// How the in-loop search samples the free rotation about the tool axis (end frame z).
struct ToolAxisSearchSettings {
  std::uint16_t samples = 36;  ///< N rotations tried, evenly over the range, 1..kMaxToolAxisSamples
  kinematics::Scalar range_rad =
      2 * std::numbers::pi_v<kinematics::Scalar>;      ///< full span, centred on the current
                                                       ///< rotation, in [0, 2 pi]
  Objective objective = Objective::kWorkingStiffness;  ///< what is maximised
};

/// The best rotation found.
struct ToolAxisAdvice {
  kinematics::Scalar rotation_rad = 0;    ///< best rotation about the tool axis relative to the
                                          ///< current posture, in [-range/2, range/2]
  kinematics::Scalar objective_now = 0;   ///< objective at the current posture
  kinematics::Scalar objective_best = 0;  ///< objective at the best rotation (>= objective_now)
  kinematics::JointVector q_best_rad = kinematics::JointVector::Zero();  ///< posture there, rad
  std::uint16_t feasible = 0;       ///< samples solvable on the current branch within limits
  std::uint16_t near_singular = 0;  ///< of those, how many were skipped as near-singular
};

/// Outcome of a search.
enum class SearchStatus : std::uint8_t {
  kOk,                ///< `out` holds the advice (rotation 0 when nothing is better)
  kRejectedInput,     ///< q_now not finite or outside the joint limits (the kernel's verdict),
                      ///< or the evaluator refused it (kStability)
  kNoFeasibleSample,  ///< no sample solvable and clear of singularities: `out` says rotation 0
                      ///< with objective_now (feasible / near_singular tell why)
  kSettingsInvalid,   ///< samples 0 or > kMaxToolAxisSamples, range not in [0, 2 pi],
                      ///< kStability without an evaluator, or the chain not of the UR structure
};

/// Same-branch search at the current TCP: T(phi) = T_now * Rz(phi); IK on ur_ik_branch_of(q_now);
/// kernel at each; best by objective. O(samples) kernel + IK calls, no heap.
[[nodiscard]] SearchStatus search_tool_axis(const stiffness::Model& model, stiffness::Workspace& ws,
                                            const kinematics::JointVector& q_now_rad,
                                            const ToolAxisSearchSettings& settings,
                                            ToolAxisAdvice& out);

/// The same with the fuzzy evaluation Objective::kStability needs (used for no other objective).
/// Adds one evaluator call per kernel call.
[[nodiscard]] SearchStatus search_tool_axis(const stiffness::Model& model, stiffness::Workspace& ws,
                                            const kinematics::JointVector& q_now_rad,
                                            const ToolAxisSearchSettings& settings,
                                            const StabilityEvaluator& evaluator,
                                            ToolAxisAdvice& out);

/// The k-th sampled rotation (k < settings.samples) of a valid `settings`, rad (see the file
/// comment): what the search tries, for callers that tabulate or plot it.
[[nodiscard]] kinematics::Scalar tool_axis_sample_rad(const ToolAxisSearchSettings& settings,
                                                      std::uint16_t k);

/// True when `settings` are accepted by the search (objective kStability needs the overload
/// with an evaluator).
[[nodiscard]] bool valid_tool_axis_settings(const ToolAxisSearchSettings& settings);

/// English name of a status, e.g. "no feasible sample".
[[nodiscard]] const char* to_string(SearchStatus status);

}  // namespace stiffis::planner
