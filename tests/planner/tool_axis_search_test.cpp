// The in-loop tool-axis search: it must find the best sample of a sweep the test computes
// itself (its own rotation, IK and kernel calls), advise rotation 0 where the current posture is
// best, reproduce the TCP, stay on the branch, refuse bad input, and allocate nothing.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <stiffis/planner/tool_axis_search.h>
#include "allocation_counter.h"
#include "planner_fixture.h"

namespace stiffis::planner {
namespace {

using kinematics::JointVector;
using kinematics::Scalar;

struct Reference {
  Scalar best = 0;
  Scalar rotation = 0;
  Scalar worst = std::numeric_limits<Scalar>::infinity();
};

// The sweep by hand: each sample's pose, the IK on the current branch, the kernel, the working
// stiffness; near-singular samples skipped, as the search documents.
Reference reference_sweep(const stiffness::Model& model, const JointVector& q_now,
                          const ToolAxisSearchSettings& settings) {
  stiffness::Workspace ws;
  stiffness::Output out;
  EXPECT_EQ(stiffness::compute(model, ws, q_now, out), stiffness::Status::kOk);
  const kinematics::Pose now = out.pose;
  Reference r{out.working_stiffness_n_per_mm, 0};
  const std::uint8_t branch = kinematics::ur_ik_branch_of(model.chain, q_now);
  for (std::uint16_t k = 0; k < settings.samples; ++k) {
    const Scalar phi = tool_axis_sample_rad(settings, k);
    kinematics::IkSolution s;
    if (kinematics::solve_ur_ik_branch(model.chain, test::turned_about_z(now, phi), branch, q_now,
                                       s) != kinematics::IkStatus::kOk) {
      continue;
    }
    if (stiffness::compute(model, ws, s.q_rad, out) != stiffness::Status::kOk) continue;
    r.worst = std::min(r.worst, out.working_stiffness_n_per_mm);
    if (out.working_stiffness_n_per_mm > r.best * (1 + 1e-6)) {
      r.best = out.working_stiffness_n_per_mm;
      r.rotation = phi;
    }
  }
  return r;
}

TEST(ToolAxisSearch, SamplesAreEvenAndCentred) {
  ToolAxisSearchSettings full;
  full.samples = 4;
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(full, 0), -std::numbers::pi);
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(full, 2), 0.0);
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(full, 3), std::numbers::pi / 2);
  ToolAxisSearchSettings part;
  part.samples = 5;
  part.range_rad = 1.0;
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(part, 0), -0.5);
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(part, 2), 0.0);
  EXPECT_DOUBLE_EQ(tool_axis_sample_rad(part, 4), 0.5);
  part.samples = 1;
  EXPECT_EQ(tool_axis_sample_rad(part, 0), 0.0);
}

TEST(ToolAxisSearch, FindsTheBestRotationOfAReferenceSweep) {
  const stiffness::Model model = test::planner_test_model();
  const JointVector q_now = test::planner_test_posture();
  const ToolAxisSearchSettings settings;  // 36 samples, full turn, working stiffness
  const Reference expected = reference_sweep(model, q_now, settings);
  // The case is only a test if turning the tool really matters here.
  ASSERT_GT(expected.best, 1.01 * expected.worst);
  ASSERT_NE(expected.rotation, 0.0);

  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  ASSERT_EQ(search_tool_axis(model, ws, q_now, settings, advice), SearchStatus::kOk);
  EXPECT_EQ(advice.feasible, settings.samples);
  EXPECT_EQ(advice.near_singular, 0u);
  // Same IK and kernel, the rotation matrix built differently: 1e-9 relative.
  EXPECT_NEAR(advice.objective_best, expected.best,
              1e-9 * expected.best);  // readme-tests: planner 1e-9
  EXPECT_NEAR(advice.rotation_rad, expected.rotation, 1e-12);
  EXPECT_GT(advice.objective_best, 1.001 * advice.objective_now);

  // The advised posture holds the TCP, turned by the advised rotation, on the same branch.
  const kinematics::Pose now = kinematics::forward_kinematics(model.chain, q_now);
  const kinematics::Pose best = kinematics::forward_kinematics(model.chain, advice.q_best_rad);
  EXPECT_LT(test::pose_distance(best, test::turned_about_z(now, advice.rotation_rad)), 1e-9);
  EXPECT_EQ(kinematics::ur_ik_branch_of(model.chain, advice.q_best_rad),
            kinematics::ur_ik_branch_of(model.chain, q_now));
  EXPECT_EQ(ws.accepted, settings.samples + 1u);  // every sample and the current posture
}

TEST(ToolAxisSearch, AdvisesRotationZeroAtTheBestPosture) {
  const stiffness::Model model = test::planner_test_model();
  stiffness::Workspace ws;
  ToolAxisAdvice first;
  ASSERT_EQ(
      search_tool_axis(model, ws, test::planner_test_posture(), ToolAxisSearchSettings{}, first),
      SearchStatus::kOk);
  ASSERT_NE(first.rotation_rad, 0.0);
  // From the best posture, the full-turn grid (10 deg steps) lands on the same rotations again,
  // so nothing is better than where the arm is.
  ToolAxisAdvice again;
  ASSERT_EQ(search_tool_axis(model, ws, first.q_best_rad, ToolAxisSearchSettings{}, again),
            SearchStatus::kOk);
  EXPECT_EQ(again.rotation_rad, 0.0);
  EXPECT_EQ(again.objective_best, again.objective_now);
  EXPECT_NEAR(again.objective_now, first.objective_best, 1e-9 * first.objective_best);
  EXPECT_EQ(again.q_best_rad, first.q_best_rad);
}

TEST(ToolAxisSearch, FlangeEndFrameTurnsOnlyJointSixSoNothingIsBetter) {
  // Without a tool the end frame's z is joint 6's axis: every rotation is the same arm posture
  // with another q6, the same stiffness up to rounding, and the advice must not chase rounding.
  const stiffness::Model model = test::planner_test_model(false);
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  ASSERT_EQ(
      search_tool_axis(model, ws, test::planner_test_posture(), ToolAxisSearchSettings{}, advice),
      SearchStatus::kOk);
  EXPECT_EQ(advice.feasible, 36u);
  EXPECT_EQ(advice.rotation_rad, 0.0);
  EXPECT_EQ(advice.objective_best, advice.objective_now);
}

TEST(ToolAxisSearch, APartialRangeStaysWithinIt) {
  const stiffness::Model model = test::planner_test_model();
  ToolAxisSearchSettings settings;
  settings.samples = 7;
  settings.range_rad = 0.6;
  const Reference expected = reference_sweep(model, test::planner_test_posture(), settings);
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  ASSERT_EQ(search_tool_axis(model, ws, test::planner_test_posture(), settings, advice),
            SearchStatus::kOk);
  EXPECT_LE(std::abs(advice.rotation_rad), 0.3 + 1e-15);
  EXPECT_NEAR(advice.rotation_rad, expected.rotation, 1e-12);
}

struct CountingEvaluator {
  int calls = 0;
  bool fail = false;
  static bool evaluate(void* context, const stiffness::Output& kernel, Scalar& stability) {
    auto* self = static_cast<CountingEvaluator*>(context);
    ++self->calls;
    stability = 20.0 - 100.0 * kernel.deflection_mm;  // stiffer -> less deflection -> more stable
    return !self->fail;
  }
};

TEST(ToolAxisSearch, StabilityComesFromTheCallersEvaluator) {
  const stiffness::Model model = test::planner_test_model();
  ToolAxisSearchSettings settings;
  settings.objective = Objective::kStability;
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  EXPECT_EQ(search_tool_axis(model, ws, test::planner_test_posture(), settings, advice),
            SearchStatus::kSettingsInvalid);  // no evaluator
  CountingEvaluator counting;
  const StabilityEvaluator evaluator{&CountingEvaluator::evaluate, &counting};
  ASSERT_EQ(search_tool_axis(model, ws, test::planner_test_posture(), settings, evaluator, advice),
            SearchStatus::kOk);
  EXPECT_EQ(counting.calls, 37);
  // Under a constant force, least deflection is most working stiffness: the same rotation.
  ToolAxisAdvice working;
  ASSERT_EQ(
      search_tool_axis(model, ws, test::planner_test_posture(), ToolAxisSearchSettings{}, working),
      SearchStatus::kOk);
  EXPECT_EQ(advice.rotation_rad, working.rotation_rad);
  counting.fail = true;
  EXPECT_EQ(search_tool_axis(model, ws, test::planner_test_posture(), settings, evaluator, advice),
            SearchStatus::kRejectedInput);
}

TEST(ToolAxisSearch, RefusesBadInputAndLeavesTheAdviceAlone) {
  const stiffness::Model model = test::planner_test_model();
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  advice.rotation_rad = 42;
  JointVector q = test::planner_test_posture();
  q(2) = std::numeric_limits<Scalar>::quiet_NaN();
  EXPECT_EQ(search_tool_axis(model, ws, q, ToolAxisSearchSettings{}, advice),
            SearchStatus::kRejectedInput);
  q = test::planner_test_posture();
  q(0) = 7.0;  // beyond +-2 pi
  EXPECT_EQ(search_tool_axis(model, ws, q, ToolAxisSearchSettings{}, advice),
            SearchStatus::kRejectedInput);
  for (const auto& [samples, range] : {std::pair<int, Scalar>{0, 1.0},
                                       {kMaxToolAxisSamples + 1, 1.0},
                                       {36, -0.1},
                                       {36, 6.3},
                                       {36, std::numeric_limits<Scalar>::quiet_NaN()}}) {
    ToolAxisSearchSettings bad;
    bad.samples = static_cast<std::uint16_t>(samples);
    bad.range_rad = range;
    EXPECT_FALSE(valid_tool_axis_settings(bad));
    EXPECT_EQ(search_tool_axis(model, ws, test::planner_test_posture(), bad, advice),
              SearchStatus::kSettingsInvalid)
        << samples << " samples, range " << range;
  }
  stiffness::Model not_ur = model;
  not_ur.chain.ur_structure = false;
  EXPECT_EQ(
      search_tool_axis(not_ur, ws, test::planner_test_posture(), ToolAxisSearchSettings{}, advice),
      SearchStatus::kSettingsInvalid);
  EXPECT_EQ(advice.rotation_rad, 42);
}

TEST(ToolAxisSearch, NoFeasibleSampleWhenEveryRotationIsNearSingular) {
  // Thresholds no posture can meet: every sample solves but is near-singular, none is advised.
  kinematics::RobotModel robot = *kinematics::find_ur_preset("ur5e");
  robot.has_tool = true;
  robot.tool.translation_m = kinematics::Vector3(0.06, 0.0, 0.12);
  stiffness::Settings settings;
  settings.singularity.wrist_sin = 1.5;
  stiffness::Model model;
  ASSERT_TRUE(stiffness::prepare_model(robot, settings, model).settings_valid);
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  ASSERT_EQ(
      search_tool_axis(model, ws, test::planner_test_posture(), ToolAxisSearchSettings{}, advice),
      SearchStatus::kNoFeasibleSample);
  EXPECT_EQ(advice.feasible, 36u);
  EXPECT_EQ(advice.near_singular, 36u);
  EXPECT_EQ(advice.rotation_rad, 0.0);
  EXPECT_EQ(advice.q_best_rad, test::planner_test_posture());
}

TEST(ToolAxisSearch, AllocatesNothing) {
  const stiffness::Model model = test::planner_test_model();
  stiffness::Workspace ws;
  ToolAxisAdvice advice;
  ToolAxisSearchSettings settings;
  settings.samples = kMaxToolAxisSamples;
  CountingEvaluator counting;
  const StabilityEvaluator evaluator{&CountingEvaluator::evaluate, &counting};
  ToolAxisSearchSettings stability = settings;
  stability.objective = Objective::kStability;
  test::AllocationScope scope;
  const SearchStatus working =
      search_tool_axis(model, ws, test::planner_test_posture(), settings, advice);
  const SearchStatus fuzzy =
      search_tool_axis(model, ws, test::planner_test_posture(), stability, evaluator, advice);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(working, SearchStatus::kOk);  // real work was counted, not an early refusal
  EXPECT_EQ(fuzzy, SearchStatus::kOk);
  EXPECT_EQ(ws.accepted, 2u * (kMaxToolAxisSamples + 1u));
}

}  // namespace
}  // namespace stiffis::planner
