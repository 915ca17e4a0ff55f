// One path point's candidates on real IK and kernel calls: every feasible cell reaches its
// rotated pose on its own branch, follows the previous point's cell (no 2 pi wrap jumps),
// respects the singularity margin, and the evaluation allocates nothing.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>
#include <vector>

#include <stiffis/planner/path_plan.h>
#include "allocation_counter.h"
#include "planner_fixture.h"

namespace stiffis::planner {
namespace {

using kinematics::JointVector;
using kinematics::Scalar;

std::vector<Scalar> full_turn(std::size_t samples) {
  std::vector<Scalar> phi(samples);
  for (std::size_t s = 0; s < samples; ++s) {
    phi[s] = -std::numbers::pi +
             2 * std::numbers::pi * static_cast<Scalar>(s) / static_cast<Scalar>(samples);
  }
  return phi;
}

TEST(PathPoint, FeasibleCellsReachTheirRotatedPoseOnTheirBranch) {
  const stiffness::Model model = test::planner_test_model();
  const JointVector q = test::planner_test_posture();
  const kinematics::Pose target = kinematics::forward_kinematics(model.chain, q);
  const std::vector<Scalar> phi = full_turn(12);
  std::vector<PathCandidate> cells(kPathBranches * phi.size());
  stiffness::Workspace ws;
  ASSERT_EQ(evaluate_path_point(model, ws, target, phi, PathPointSettings{}, {}, q, cells),
            PathStatus::kOk);
  int feasible = 0;
  for (std::size_t b = 0; b < kPathBranches; ++b) {
    for (std::size_t s = 0; s < phi.size(); ++s) {
      const PathCandidate& c = cells[candidate_index(0, b, s, phi.size())];
      if (!c.feasible) continue;
      ++feasible;
      EXPECT_LT(test::pose_distance(kinematics::forward_kinematics(model.chain, c.q_rad),
                                    test::turned_about_z(target, phi[s])),
                1e-9);
      EXPECT_EQ(kinematics::ur_ik_branch_of(model.chain, c.q_rad), b);
      EXPECT_GT(c.objective, 0);
    }
  }
  // A regular posture in the middle of the workspace: most branches reach most rotations.
  EXPECT_GT(feasible, 40);
}

TEST(PathPoint, CellsFollowThePreviousPointsCell) {
  // Two points 1 mm apart: each cell of the second, wrapped near the same cell of the first,
  // moves every joint by far less than a wrap (2 pi) and than a degree.
  const stiffness::Model model = test::planner_test_model();
  const JointVector q = test::planner_test_posture();
  kinematics::Pose first = kinematics::forward_kinematics(model.chain, q);
  kinematics::Pose second = first;
  second.translation_m.x() += 0.001;
  const std::vector<Scalar> phi = full_turn(8);
  std::vector<PathCandidate> a(kPathBranches * phi.size());
  std::vector<PathCandidate> b(a.size());
  stiffness::Workspace ws;
  ASSERT_EQ(evaluate_path_point(model, ws, first, phi, PathPointSettings{}, {}, q, a),
            PathStatus::kOk);
  // A reference 2 pi away in q6 must not matter: the previous cells decide.
  JointVector far = q;
  far(5) -= 2 * std::numbers::pi;
  ASSERT_EQ(evaluate_path_point(model, ws, second, phi, PathPointSettings{}, a, far, b),
            PathStatus::kOk);
  int both = 0;
  for (std::size_t cell = 0; cell < a.size(); ++cell) {
    if (!a[cell].feasible || !b[cell].feasible) continue;
    ++both;
    EXPECT_TRUE(within_joint_step(a[cell].q_rad, b[cell].q_rad, 1.0 * std::numbers::pi / 180))
        << "cell " << cell << ": " << (b[cell].q_rad - a[cell].q_rad).transpose();
  }
  EXPECT_GT(both, 20);
}

TEST(PathPoint, TheSingularityMarginMakesCellsInfeasible) {
  const stiffness::Model model = test::planner_test_model();
  const JointVector q = test::planner_test_posture();
  const kinematics::Pose target = kinematics::forward_kinematics(model.chain, q);
  const std::vector<Scalar> phi = full_turn(12);
  std::vector<PathCandidate> none(kPathBranches * phi.size());
  std::vector<PathCandidate> strict(none.size());
  stiffness::Workspace ws;
  ASSERT_EQ(evaluate_path_point(model, ws, target, phi, PathPointSettings{}, {}, q, none),
            PathStatus::kOk);
  // The margin at the median |sin q5| of the unconstrained cells: about half must go.
  std::vector<Scalar> wrist;
  for (const PathCandidate& c : none) {
    if (c.feasible) wrist.push_back(std::abs(std::sin(c.q_rad(4))));
  }
  ASSERT_GT(wrist.size(), 10u);
  std::nth_element(wrist.begin(), wrist.begin() + static_cast<std::ptrdiff_t>(wrist.size() / 2),
                   wrist.end());
  const Scalar margin = wrist[wrist.size() / 2];
  PathPointSettings settings;
  settings.margin.wrist_sin = margin;
  ASSERT_EQ(evaluate_path_point(model, ws, target, phi, settings, {}, q, strict), PathStatus::kOk);
  int dropped = 0;
  int kept = 0;
  for (std::size_t cell = 0; cell < none.size(); ++cell) {
    if (strict[cell].feasible) {
      ++kept;
      EXPECT_TRUE(none[cell].feasible);
      EXPECT_GE(std::abs(std::sin(strict[cell].q_rad(4))), margin);
    } else if (none[cell].feasible) {
      ++dropped;
      EXPECT_LT(std::abs(std::sin(none[cell].q_rad(4))), margin);
    }
  }
  EXPECT_GT(kept, 0);
  EXPECT_GT(dropped, 0);
}

TEST(PathPoint, RefusesBadSettingsAndShortStorage) {
  const stiffness::Model model = test::planner_test_model();
  const JointVector q = test::planner_test_posture();
  const kinematics::Pose target = kinematics::forward_kinematics(model.chain, q);
  std::vector<Scalar> phi = full_turn(4);
  std::vector<PathCandidate> cells(kPathBranches * phi.size());
  stiffness::Workspace ws;
  EXPECT_EQ(evaluate_path_point(model, ws, target, {}, PathPointSettings{}, {}, q, cells),
            PathStatus::kSettingsInvalid);
  PathPointSettings stability;
  stability.objective = Objective::kStability;
  EXPECT_EQ(evaluate_path_point(model, ws, target, phi, stability, {}, q, cells),
            PathStatus::kSettingsInvalid);
  EXPECT_EQ(evaluate_path_point(model, ws, target, phi, PathPointSettings{}, {}, q,
                                std::span(cells).first(cells.size() - 1)),
            PathStatus::kStorageTooSmall);
  EXPECT_EQ(evaluate_path_point(model, ws, target, phi, PathPointSettings{},
                                std::span(cells).first(3), q, cells),
            PathStatus::kStorageTooSmall);
  phi[1] = std::numeric_limits<Scalar>::infinity();
  EXPECT_EQ(evaluate_path_point(model, ws, target, phi, PathPointSettings{}, {}, q, cells),
            PathStatus::kSettingsInvalid);
}

TEST(PathPoint, AllocatesNothing) {
  const stiffness::Model model = test::planner_test_model();
  const JointVector q = test::planner_test_posture();
  const kinematics::Pose target = kinematics::forward_kinematics(model.chain, q);
  const std::vector<Scalar> phi = full_turn(72);
  std::vector<PathCandidate> a(kPathBranches * phi.size());
  std::vector<PathCandidate> b(a.size());
  stiffness::Workspace ws;
  test::AllocationScope scope;
  const PathStatus first =
      evaluate_path_point(model, ws, target, phi, PathPointSettings{}, {}, q, a);
  const PathStatus second =
      evaluate_path_point(model, ws, target, phi, PathPointSettings{}, a, q, b);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(first, PathStatus::kOk);
  EXPECT_EQ(second, PathStatus::kOk);
  EXPECT_GT(ws.accepted, 500u);  // the kernel really ran
}

}  // namespace
}  // namespace stiffis::planner
