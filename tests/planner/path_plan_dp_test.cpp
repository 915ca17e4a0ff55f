// The path dynamic programme against brute force: on small random candidate tables (no IK, no
// kernel: hand-made postures and objectives) every branch's every sample sequence is enumerated,
// and the programme's optimum must equal the enumeration's, for max-min (then sum) and for mean.
// Values are compared exactly: both sum the same objectives in path order.

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include <stiffis/planner/path_plan.h>
#include "allocation_counter.h"

namespace stiffis::planner {
namespace {

using kinematics::JointVector;
using kinematics::Scalar;

struct Table {
  std::size_t points = 0;
  std::uint16_t samples = 0;
  std::vector<PathCandidate> cells;
};

// Each (branch, sample) track drifts by up to 0.6 x the step bound per joint and point, and
// one point in four jumps by 1.5 x the bound on one joint; neighbouring samples start 0.7 x the
// bound apart. So the bound prunes some transitions and allows others. About one cell in six
// is infeasible.
Table random_table(std::mt19937_64& rng, std::size_t points, std::uint16_t samples,
                   Scalar step_rad) {
  std::uniform_real_distribution<Scalar> unit(0, 1);
  std::uniform_real_distribution<Scalar> move(-0.6 * step_rad, 0.6 * step_rad);
  std::uniform_int_distribution<Eigen::Index> joint(0, 5);
  Table t{points, samples, std::vector<PathCandidate>(points * kPathBranches * samples)};
  for (std::size_t b = 0; b < kPathBranches; ++b) {
    for (std::size_t s = 0; s < samples; ++s) {
      JointVector q = JointVector::Constant(static_cast<Scalar>(s) * 0.7 * step_rad);
      for (std::size_t p = 0; p < points; ++p) {
        for (Eigen::Index j = 0; j < 6; ++j) q(j) += move(rng);
        if (unit(rng) < 0.25) q(joint(rng)) += 1.5 * step_rad;
        PathCandidate& c = t.cells[candidate_index(p, b, s, samples)];
        c.q_rad = q;
        // Objectives on a coarse grid, so that ties between plans really occur.
        c.objective = std::round(unit(rng) * 20) * 50;
        c.feasible = unit(rng) > 1.0 / 6;
      }
    }
  }
  return t;
}

struct Best {
  bool found = false;
  Scalar min = 0;
  Scalar sum = 0;
};

// Every sequence of samples on every branch, with the programme's criterion: lexicographic
// (min, sum) for the weakest point, sum for the mean.
Best brute_force(const Table& t, const PathPlanSettings& settings) {
  Best best;
  std::vector<std::size_t> seq(t.points, 0);
  for (std::size_t b = 0; b < kPathBranches; ++b) {
    std::fill(seq.begin(), seq.end(), 0);
    while (true) {
      bool ok = true;
      Scalar min = std::numeric_limits<Scalar>::infinity();
      Scalar sum = 0;
      for (std::size_t p = 0; p < t.points && ok; ++p) {
        const PathCandidate& c = t.cells[candidate_index(p, b, seq[p], t.samples)];
        ok = c.feasible;
        if (ok && p > 0) {
          const PathCandidate& prev = t.cells[candidate_index(p - 1, b, seq[p - 1], t.samples)];
          ok = (c.q_rad - prev.q_rad).cwiseAbs().maxCoeff() <= settings.max_joint_step_rad;
        }
        min = std::min(min, c.objective);
        sum += c.objective;
      }
      if (ok) {
        const bool better =
            !best.found || (settings.aggregate == Aggregate::kMean
                                ? sum > best.sum
                                : (min > best.min || (min == best.min && sum > best.sum)));
        if (better) best = Best{true, min, sum};
      }
      std::size_t digit = 0;
      while (digit < t.points && ++seq[digit] == t.samples) seq[digit++] = 0;
      if (digit == t.points) break;
    }
  }
  return best;
}

struct Plan {
  PathStatus status = PathStatus::kOk;
  PathPlanResult result;
  std::vector<std::uint16_t> sample_of_point;
};

Plan run_plan(const Table& t, const PathPlanSettings& settings) {
  std::vector<std::uint16_t> predecessor(path_predecessor_cells(t.points, t.samples));
  std::vector<Scalar> values(path_value_cells(t.samples));
  Plan plan;
  plan.sample_of_point.assign(t.points, 0);
  plan.status = plan_path(t.cells, t.points, t.samples, settings, predecessor, values,
                          plan.sample_of_point, plan.result);
  return plan;
}

// The plan the programme returns must be a real path: feasible cells, steps within the bound,
// and the figures it reports.
void expect_consistent(const Table& t, const PathPlanSettings& settings, const Plan& plan) {
  Scalar min = std::numeric_limits<Scalar>::infinity();
  Scalar sum = 0;
  for (std::size_t p = 0; p < t.points; ++p) {
    const PathCandidate& c =
        t.cells[candidate_index(p, plan.result.branch, plan.sample_of_point[p], t.samples)];
    EXPECT_TRUE(c.feasible) << "point " << p;
    if (p > 0) {
      const PathCandidate& prev = t.cells[candidate_index(p - 1, plan.result.branch,
                                                          plan.sample_of_point[p - 1], t.samples)];
      EXPECT_TRUE(within_joint_step(prev.q_rad, c.q_rad, settings.max_joint_step_rad))
          << "point " << p;
    }
    min = std::min(min, c.objective);
    sum += c.objective;
  }
  EXPECT_EQ(plan.result.objective_min, min);
  EXPECT_EQ(plan.result.objective_mean, sum / static_cast<Scalar>(t.points));
}

TEST(PathPlanDp, EqualsBruteForceOnRandomSmallPaths) {
  std::mt19937_64 rng(20261222);
  int found = 0;
  int not_found = 0;
  int bound_mattered = 0;  // trials whose optimum without the step bound is better
  for (int trial = 0; trial < 300; ++trial) {  // readme-tests: planner 300
    const std::size_t points = 1 + static_cast<std::size_t>(trial % 5);    // 1..5
    const auto samples = static_cast<std::uint16_t>(1 + (trial / 5) % 4);  // 1..4
    PathPlanSettings settings;
    settings.max_joint_step_rad = 0.1;
    settings.aggregate = trial % 2 == 0 ? Aggregate::kWeakestPoint : Aggregate::kMean;
    const Table t = random_table(rng, points, samples, settings.max_joint_step_rad);
    const Best expected = brute_force(t, settings);
    PathPlanSettings unbounded = settings;
    unbounded.max_joint_step_rad = 1e9;
    const Best free = brute_force(t, unbounded);
    if (free.found != expected.found || free.min != expected.min || free.sum != expected.sum) {
      ++bound_mattered;
    }
    const Plan plan = run_plan(t, settings);
    SCOPED_TRACE("trial " + std::to_string(trial));
    if (!expected.found) {
      EXPECT_EQ(plan.status, PathStatus::kNoFeasiblePath);
      ++not_found;
      continue;
    }
    ++found;
    ASSERT_EQ(plan.status, PathStatus::kOk);
    EXPECT_EQ(plan.result.objective_min, expected.min);
    EXPECT_EQ(plan.result.objective_mean * static_cast<Scalar>(points), expected.sum);
    expect_consistent(t, settings, plan);
  }
  // Both outcomes must occur, or the trials test less than they claim.
  EXPECT_GT(found, 150);
  EXPECT_GT(not_found, 5);
  EXPECT_GT(bound_mattered, 50);
}

TEST(PathPlanDp, WeakestPointAndMeanChooseDifferentPaths) {
  // Branch 0, 2 points, 2 samples: sample 0 is steady (60, 60), sample 1 has a high and a low
  // point (100, 40). Max-min keeps sample 0 (min 60); the mean takes sample 1 (mean 70).
  Table t{2, 2, std::vector<PathCandidate>(2 * kPathBranches * 2)};
  const Scalar objectives[2][2] = {{60, 100}, {60, 40}};
  for (std::size_t p = 0; p < 2; ++p) {
    for (std::size_t s = 0; s < 2; ++s) {
      PathCandidate& c = t.cells[candidate_index(p, 0, s, 2)];
      c.feasible = true;
      c.objective = objectives[p][s];
      c.q_rad = JointVector::Constant(0.01 * static_cast<Scalar>(s));
    }
  }
  PathPlanSettings settings;
  settings.max_joint_step_rad = 0.001;  // no switching between the two samples
  Plan weakest = run_plan(t, settings);
  ASSERT_EQ(weakest.status, PathStatus::kOk);
  EXPECT_EQ(weakest.sample_of_point, (std::vector<std::uint16_t>{0, 0}));
  EXPECT_EQ(weakest.result.objective_min, 60);
  settings.aggregate = Aggregate::kMean;
  Plan mean = run_plan(t, settings);
  ASSERT_EQ(mean.status, PathStatus::kOk);
  EXPECT_EQ(mean.sample_of_point, (std::vector<std::uint16_t>{1, 1}));
  EXPECT_EQ(mean.result.objective_mean, 70);
  // With a step bound that allows switching, max-min takes 100 then 60.
  settings.aggregate = Aggregate::kWeakestPoint;
  settings.max_joint_step_rad = 0.1;
  Plan switching = run_plan(t, settings);
  EXPECT_EQ(switching.sample_of_point, (std::vector<std::uint16_t>{1, 0}));
  EXPECT_EQ(switching.result.objective_mean, 80);
}

TEST(PathPlanDp, NeverChangesBranch) {
  // Branch 3 is best at point 0, branch 5 at point 1; a branch change would give min 90, staying
  // gives min 10: the plan stays on one branch.
  Table t{2, 1, std::vector<PathCandidate>(2 * kPathBranches)};
  for (std::size_t b = 0; b < kPathBranches; ++b) {
    for (std::size_t p = 0; p < 2; ++p) {
      PathCandidate& c = t.cells[candidate_index(p, b, 0, 1)];
      c.feasible = b == 3 || b == 5;
      c.objective = (b == 3) == (p == 0) ? 90 : 10;
    }
  }
  const Plan plan = run_plan(t, PathPlanSettings{});
  ASSERT_EQ(plan.status, PathStatus::kOk);
  EXPECT_EQ(plan.result.objective_min, 10);
  EXPECT_EQ(plan.result.branch, 3);  // the tie goes to the lower branch
}

TEST(PathPlanDp, RefusesBadSettingsAndShortStorage) {
  std::mt19937_64 rng(7);
  const Table t = random_table(rng, 3, 2, 0.1);
  std::vector<std::uint16_t> predecessor(path_predecessor_cells(3, 2));
  std::vector<Scalar> values(path_value_cells(2));
  std::vector<std::uint16_t> chosen(3);
  PathPlanResult result;
  result.branch = 99;
  PathPlanSettings bad_step;
  bad_step.max_joint_step_rad = 0;
  EXPECT_EQ(plan_path(t.cells, 3, 2, bad_step, predecessor, values, chosen, result),
            PathStatus::kSettingsInvalid);
  bad_step.max_joint_step_rad = std::numeric_limits<Scalar>::quiet_NaN();
  EXPECT_EQ(plan_path(t.cells, 3, 2, bad_step, predecessor, values, chosen, result),
            PathStatus::kSettingsInvalid);
  EXPECT_EQ(plan_path(t.cells, 3, 0, PathPlanSettings{}, predecessor, values, chosen, result),
            PathStatus::kSettingsInvalid);
  EXPECT_EQ(plan_path(t.cells, 0, 2, PathPlanSettings{}, predecessor, values, chosen, result),
            PathStatus::kSettingsInvalid);
  EXPECT_EQ(plan_path(t.cells, 4, 2, PathPlanSettings{}, predecessor, values, chosen, result),
            PathStatus::kStorageTooSmall);  // 4 points in a 3-point table
  EXPECT_EQ(plan_path(t.cells, 3, 2, PathPlanSettings{},
                      std::span(predecessor).first(predecessor.size() - 1), values, chosen, result),
            PathStatus::kStorageTooSmall);
  EXPECT_EQ(plan_path(t.cells, 3, 2, PathPlanSettings{}, predecessor,
                      std::span(values).first(values.size() - 1), chosen, result),
            PathStatus::kStorageTooSmall);
  EXPECT_EQ(plan_path(t.cells, 3, 2, PathPlanSettings{}, predecessor, values,
                      std::span(chosen).first(2), result),
            PathStatus::kStorageTooSmall);
  EXPECT_EQ(result.branch, 99);  // untouched on every refusal
}

TEST(PathPlanDp, AllocatesNothing) {
  std::mt19937_64 rng(11);
  const Table t = random_table(rng, 40, 12, 0.1);
  std::vector<std::uint16_t> predecessor(path_predecessor_cells(40, 12));
  std::vector<Scalar> values(path_value_cells(12));
  std::vector<std::uint16_t> chosen(40);
  PathPlanResult result;
  PathPlanSettings settings;
  settings.max_joint_step_rad = 10;  // every transition allowed: a plan surely exists
  test::AllocationScope scope;
  const PathStatus weakest =
      plan_path(t.cells, 40, 12, settings, predecessor, values, chosen, result);
  settings.aggregate = Aggregate::kMean;
  const PathStatus mean = plan_path(t.cells, 40, 12, settings, predecessor, values, chosen, result);
  EXPECT_EQ(scope.count(), 0u);
  // The scope must have seen real work, not two early refusals.
  EXPECT_EQ(weakest, PathStatus::kOk);
  EXPECT_EQ(mean, PathStatus::kOk);
}

TEST(PathPlanBaseline, NearestFeasibleBranchToTheStartPosture) {
  std::vector<PathCandidate> cells(kPathBranches);
  for (std::size_t b = 0; b < kPathBranches; ++b) {
    cells[b].q_rad = JointVector::Constant(static_cast<Scalar>(b));
    cells[b].feasible = b != 2;
  }
  std::uint8_t branch = 99;
  ASSERT_TRUE(nearest_branch(cells, JointVector::Constant(2.2), branch));
  EXPECT_EQ(branch, 3);  // 2 is nearer but not feasible
  for (PathCandidate& c : cells) c.feasible = false;
  branch = 99;
  EXPECT_FALSE(nearest_branch(cells, JointVector::Zero(), branch));
  EXPECT_EQ(branch, 99);
}

}  // namespace
}  // namespace stiffis::planner
