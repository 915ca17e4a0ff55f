// Differential test against Orocos KDL, the anchor: pose and base-frame Jacobian of every UR
// preset (with and without a tool) and of random general 6R arms, at thousands of random
// postures. Tolerance 1e-12 x reach: both sides evaluate the same six link products in double
// precision; each product adds a few ulps (2.2e-16) of the reach, so after six links and the
// Jacobian's cross products the expected disagreement is ~1e-15 x reach. 1e-12 leaves a
// thousandfold margin for KDL's different operation order while still catching any modelling
// error (a wrong sign or a swapped DH term shows up at 1e-2 or more).

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include "allocation_counter.h"
#include "kdl_chain.h"
#include "random_postures.h"

namespace stiffis::kinematics {
namespace {

constexpr int kPosturesPerArm = 4000;         // readme-tests: kinematics 4,000
constexpr double kRelativeTolerance = 1e-12;  // readme-tests: kinematics 1e-12

// KDL indexes by unsigned int and Eigen by Eigen::Index, which is int on 32-bit targets: the
// loops count in int, which converts to Eigen::Index without a sign change on every target.
unsigned kdl_index(int i) {
  return static_cast<unsigned>(i);
}

struct Disagreement {
  double position = 0;          // m
  double rotation = 0;          // dimensionless
  double jacobian_linear = 0;   // m/rad
  double jacobian_angular = 0;  // 1
};

Disagreement compare_with_kdl(const RobotModel& model, std::uint64_t seed) {
  Chain chain;
  EXPECT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  const KDL::Chain reference = test::kdl_chain(model);
  KDL::ChainFkSolverPos_recursive fk(reference);
  KDL::ChainJntToJacSolver jac(reference);
  KDL::JntArray q_kdl(6);
  KDL::Frame pose_kdl;
  KDL::Jacobian jacobian_kdl(6);
  std::mt19937_64 rng(seed);
  Disagreement worst;
  for (int n = 0; n < kPosturesPerArm; ++n) {
    const JointVector q = test::random_posture(model, rng);
    for (int i = 0; i < 6; ++i) q_kdl(kdl_index(i)) = q(i);
    EXPECT_GE(fk.JntToCart(q_kdl, pose_kdl), 0);
    EXPECT_GE(jac.JntToJac(q_kdl, jacobian_kdl), 0);
    JointFrames frames;
    Jacobian jacobian;
    pose_and_jacobian(chain, q, frames, jacobian);
    const Pose alone = forward_kinematics(chain, q);
    for (int r = 0; r < 3; ++r) {
      worst.position =
          std::max(worst.position, std::abs(frames.end.translation_m(r) - pose_kdl.p(r)));
      worst.position = std::max(worst.position, std::abs(alone.translation_m(r) - pose_kdl.p(r)));
      for (int c = 0; c < 3; ++c) {
        worst.rotation =
            std::max(worst.rotation, std::abs(frames.end.rotation(r, c) - pose_kdl.M(r, c)));
        worst.rotation =
            std::max(worst.rotation, std::abs(alone.rotation(r, c) - pose_kdl.M(r, c)));
      }
    }
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        const double d = std::abs(jacobian(r, c) - jacobian_kdl(kdl_index(r), kdl_index(c)));
        double& slot = r < 3 ? worst.jacobian_linear : worst.jacobian_angular;
        slot = std::max(slot, d);
      }
    }
  }
  return worst;
}

void expect_agreement(const RobotModel& model, std::uint64_t seed) {
  Chain chain;
  ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  const Disagreement worst = compare_with_kdl(model, seed);
  const double tolerance = kRelativeTolerance * chain.reach_m;
  EXPECT_LE(worst.position, tolerance) << model.name_view();
  EXPECT_LE(worst.rotation, kRelativeTolerance) << model.name_view();
  EXPECT_LE(worst.jacobian_linear, tolerance) << model.name_view();
  EXPECT_LE(worst.jacobian_angular, kRelativeTolerance) << model.name_view();
}

TEST(KdlDifferential, EveryUrPresetAtFlange) {
  ASSERT_EQ(ur_presets().size(), 7u);  // readme-tests: kinematics 7
  std::uint64_t seed = 1;
  for (const RobotModel& preset : ur_presets()) expect_agreement(preset, seed++);
}

TEST(KdlDifferential, EveryUrPresetWithTool) {
  std::uint64_t seed = 100;
  for (const RobotModel& preset : ur_presets()) {
    RobotModel with_tool = preset;
    with_tool.has_tool = true;
    with_tool.tool = test::typical_tool();
    expect_agreement(with_tool, seed++);
  }
}

TEST(KdlDifferential, RandomGeneralArmsWithOffsets) {
  std::mt19937_64 rng(42);
  for (int arm = 0; arm < 10; ++arm) {  // readme-tests: kinematics 10
    RobotModel model = test::random_arm(rng);
    if (arm % 2 == 1) {
      model.has_tool = true;
      model.tool = test::typical_tool();
    }
    Chain chain;
    ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
    EXPECT_FALSE(chain.ur_structure);
    expect_agreement(model, 1000 + static_cast<std::uint64_t>(arm));
  }
}

TEST(KdlDifferential, EndFrameJacobianMatchesKdlChangeBase) {
  // KDL's Jacobian::changeBase(R^T) expresses the same twist in the end frame.
  const RobotModel& model = *find_ur_preset("ur5e");
  Chain chain;
  ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  const KDL::Chain reference = test::kdl_chain(model);
  KDL::ChainFkSolverPos_recursive fk(reference);
  KDL::ChainJntToJacSolver jac(reference);
  std::mt19937_64 rng(7);
  for (int n = 0; n < 1000; ++n) {
    const JointVector q = test::random_posture(model, rng);
    KDL::JntArray q_kdl(6);
    for (int i = 0; i < 6; ++i) q_kdl(kdl_index(i)) = q(i);
    KDL::Frame pose_kdl;
    KDL::Jacobian jacobian_kdl(6);
    fk.JntToCart(q_kdl, pose_kdl);
    jac.JntToJac(q_kdl, jacobian_kdl);
    jacobian_kdl.changeBase(pose_kdl.M.Inverse());
    const Jacobian mine = jacobian_end_frame(chain, q);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) {
        ASSERT_NEAR(mine(r, c), jacobian_kdl(kdl_index(r), kdl_index(c)),
                    kRelativeTolerance * chain.reach_m);
      }
    }
  }
}

TEST(KdlDifferential, OwnPassAllocatesNothing) {
  Chain chain;
  ASSERT_EQ(prepare_chain(*find_ur_preset("ur10e"), chain).error, ModelError::kNone);
  std::mt19937_64 rng(3);
  std::vector<JointVector> postures;
  for (int n = 0; n < 1000; ++n) postures.push_back(test::random_posture(chain.model, rng));
  JointFrames frames;
  Jacobian jacobian;
  double sink = 0;
  test::AllocationScope scope;
  for (const JointVector& q : postures) {
    pose_and_jacobian(chain, q, frames, jacobian);
    sink += jacobian(0, 0);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace stiffis::kinematics
