#include <stiffis/planner/path_plan.h>

#include <cmath>
#include <limits>
#include <utility>

#include "rotated_candidate.h"

namespace stiffis::planner {

namespace {

using kinematics::Scalar;
constexpr Scalar kNoValue = -std::numeric_limits<Scalar>::infinity();

// One pass of the programme over cells with objective >= floor. Weakest: the value of a cell is
// the best smallest objective of a path ending there; otherwise the best sum. Writes predecessors
// when `predecessor` is not empty. Returns the best final value; `best_branch`/`best_sample` its
// cell (kNoValue: none).
Scalar run_pass(std::span<const PathCandidate> candidates, std::size_t points, std::size_t samples,
                const PathPlanSettings& settings, bool weakest, Scalar floor,
                std::span<std::uint16_t> predecessor, std::span<Scalar> values,
                std::size_t& best_branch, std::size_t& best_sample) {
  const std::size_t row = kPathBranches * samples;
  std::span<Scalar> previous = values.first(row);
  std::span<Scalar> current = values.subspan(row, row);
  const auto usable = [&](std::size_t index) {
    return candidates[index].feasible && candidates[index].objective >= floor;
  };
  for (std::size_t cell = 0; cell < row; ++cell) {
    previous[cell] = usable(cell) ? candidates[cell].objective : kNoValue;
    if (!predecessor.empty()) predecessor[cell] = kNoPredecessor;
  }
  for (std::size_t point = 1; point < points; ++point) {
    for (std::size_t branch = 0; branch < kPathBranches; ++branch) {
      for (std::size_t sample = 0; sample < samples; ++sample) {
        const std::size_t here = candidate_index(point, branch, sample, samples);
        const std::size_t cell = branch * samples + sample;
        Scalar best = kNoValue;
        std::uint16_t from = kNoPredecessor;
        if (usable(here)) {
          const PathCandidate& to = candidates[here];
          for (std::size_t before = 0; before < samples; ++before) {
            const Scalar reached = previous[branch * samples + before];
            if (reached == kNoValue) continue;
            const PathCandidate& origin =
                candidates[candidate_index(point - 1, branch, before, samples)];
            if (!within_joint_step(origin.q_rad, to.q_rad, settings.max_joint_step_rad)) continue;
            const Scalar value =
                weakest ? std::fmin(reached, to.objective) : reached + to.objective;
            if (value > best) {
              best = value;
              from = static_cast<std::uint16_t>(before);
            }
          }
        }
        current[cell] = best;
        if (!predecessor.empty()) predecessor[here] = from;
      }
    }
    std::swap(previous, current);
  }
  Scalar best = kNoValue;
  for (std::size_t cell = 0; cell < row; ++cell) {
    if (previous[cell] > best) {
      best = previous[cell];
      best_branch = cell / samples;
      best_sample = cell % samples;
    }
  }
  return best;
}

}  // namespace

bool within_joint_step(const kinematics::JointVector& a, const kinematics::JointVector& b,
                       Scalar max_step_rad) {
  return ((b - a).cwiseAbs().array() <= max_step_rad).all();
}

PathStatus evaluate_path_point(const stiffness::Model& model, stiffness::Workspace& ws,
                               const kinematics::Pose& target,
                               std::span<const Scalar> tool_axis_rad,
                               const PathPointSettings& settings,
                               std::span<const PathCandidate> previous,
                               const kinematics::JointVector& reference_rad,
                               std::span<PathCandidate> out) {
  const std::size_t samples = tool_axis_rad.size();
  if (samples == 0 || samples > kMaxPathSamples || !model.chain.ur_structure ||
      (settings.objective == Objective::kStability &&
       (settings.evaluator == nullptr || settings.evaluator->evaluate == nullptr))) {
    return PathStatus::kSettingsInvalid;
  }
  for (const Scalar phi : tool_axis_rad) {
    if (!std::isfinite(phi)) return PathStatus::kSettingsInvalid;
  }
  const std::size_t row = kPathBranches * samples;
  if (out.size() < row || (!previous.empty() && previous.size() < row)) {
    return PathStatus::kStorageTooSmall;
  }
  stiffness::Output kernel;
  const detail::CandidateContext context{
      &model, &ws, &kernel, settings.objective, settings.evaluator, &settings.margin};
  for (std::size_t sample = 0; sample < samples; ++sample) {
    const kinematics::Pose rotated = detail::rotate_about_tool_axis(target, tool_axis_rad[sample]);
    for (std::size_t branch = 0; branch < kPathBranches; ++branch) {
      const std::size_t cell = candidate_index(0, branch, sample, samples);
      const bool follow = !previous.empty() && previous[cell].feasible;
      PathCandidate candidate;
      candidate.feasible =
          detail::evaluate_candidate(context, rotated, static_cast<std::uint8_t>(branch),
                                     follow ? previous[cell].q_rad : reference_rad, candidate.q_rad,
                                     candidate.objective) == detail::CandidateVerdict::kFeasible;
      out[cell] = candidate;
    }
  }
  return PathStatus::kOk;
}

PathStatus plan_path(std::span<const PathCandidate> candidates, std::size_t points,
                     std::uint16_t samples, const PathPlanSettings& settings,
                     std::span<std::uint16_t> predecessor, std::span<Scalar> values,
                     std::span<std::uint16_t> sample_of_point, PathPlanResult& result) {
  if (points == 0 || samples == 0 || samples > kMaxPathSamples ||
      !std::isfinite(settings.max_joint_step_rad) || !(settings.max_joint_step_rad > 0)) {
    return PathStatus::kSettingsInvalid;
  }
  if (candidates.size() < points * kPathBranches * samples ||
      predecessor.size() < path_predecessor_cells(points, samples) ||
      values.size() < path_value_cells(samples) || sample_of_point.size() < points) {
    return PathStatus::kStorageTooSmall;
  }
  std::size_t branch = 0;
  std::size_t sample = 0;
  Scalar floor = kNoValue;
  if (settings.aggregate == Aggregate::kWeakestPoint) {
    floor =
        run_pass(candidates, points, samples, settings, true, kNoValue, {}, values, branch, sample);
    if (floor == kNoValue) return PathStatus::kNoFeasiblePath;
  }
  const Scalar sum = run_pass(candidates, points, samples, settings, false, floor, predecessor,
                              values, branch, sample);
  if (sum == kNoValue) return PathStatus::kNoFeasiblePath;

  Scalar smallest = std::numeric_limits<Scalar>::infinity();
  for (std::size_t point = points; point-- > 0;) {
    sample_of_point[point] = static_cast<std::uint16_t>(sample);
    const std::size_t here = candidate_index(point, branch, sample, samples);
    smallest = std::fmin(smallest, candidates[here].objective);
    if (point > 0) sample = predecessor[here];
  }
  result.branch = static_cast<std::uint8_t>(branch);
  result.objective_min = smallest;
  result.objective_mean = sum / static_cast<Scalar>(points);
  return PathStatus::kOk;
}

bool nearest_branch(std::span<const PathCandidate> point_cells,
                    const kinematics::JointVector& start_rad, std::uint8_t& branch) {
  Scalar nearest = std::numeric_limits<Scalar>::infinity();
  bool found = false;
  for (std::size_t b = 0; b < kPathBranches && b < point_cells.size(); ++b) {
    if (!point_cells[b].feasible) continue;
    const Scalar distance = (point_cells[b].q_rad - start_rad).cwiseAbs().maxCoeff();
    if (distance < nearest) {
      nearest = distance;
      branch = static_cast<std::uint8_t>(b);
      found = true;
    }
  }
  return found;
}

const char* to_string(PathStatus status) {
  switch (status) {
    case PathStatus::kOk:
      return "ok";
    case PathStatus::kSettingsInvalid:
      return "planner settings invalid (samples, rotations, joint step, evaluator or a non-UR arm)";
    case PathStatus::kStorageTooSmall:
      return "planner storage smaller than the path needs";
    case PathStatus::kNoFeasiblePath:
      return "no feasible path (no branch passes every point within the joint-step bound)";
  }
  return "unknown path status";
}

}  // namespace stiffis::planner
