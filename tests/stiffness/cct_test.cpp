// The conservative congruence transformation (Chen & Kao 2000): the complementary stiffness
// K_C = d(J^T w)/dq from the closed-form Jacobian derivative against finite differences of the
// joint torques, and the CCT compliance C = J (K_theta - K_C)^-1 J^T with its positive-
// definiteness guard.
//
// Tolerance for the finite differences: step 1e-7, error <= 1e-8 x max(reach, 1 m) for a unit
// wrench |w| = 1 (truncation ~1e-15, rounding ~eps/h = 2.2e-9; see
// tests/kinematics/jacobian_test.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <Eigen/LU>

#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>
#include "random_postures.h"

namespace stiffis::stiffness {
namespace {

using kinematics::find_ur_preset;
using kinematics::RobotModel;

constexpr double kStep = 1e-7;  // readme-tests: jacobian 1e-7

Matrix6 complementary_at(const kinematics::Chain& chain, const JointVector& q, const Vector6& w) {
  kinematics::JointFrames frames;
  kinematics::joint_frames(chain, q, frames);
  std::array<Jacobian, 6> derivative;
  kinematics::jacobian_derivative(frames, derivative);
  return complementary_stiffness(derivative, w);
}

TEST(Cct, ComplementaryStiffnessMatchesFiniteDifferenceOfJointTorques) {
  std::vector<RobotModel> arms(kinematics::ur_presets().begin(), kinematics::ur_presets().end());
  std::mt19937_64 rng(41);
  for (int i = 0; i < 3; ++i) arms.push_back(test::random_arm(rng));
  std::normal_distribution<double> load(0, 50);
  double worst = 0;
  for (const RobotModel& robot : arms) {
    kinematics::Chain chain;
    ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
    for (int n = 0; n < 200; ++n) {
      const JointVector q = test::random_posture(robot, rng);
      Vector6 w;
      for (Eigen::Index i = 0; i < 6; ++i) w(i) = load(rng);
      // K_C is linear in w and so is every error term of the difference quotient, so the
      // check is per unit wrench: w scaled to |w| = 1 (random loads are ~120 N, which a bound
      // scaled by |w| would have let through at 120x the stated 1e-8 x reach).
      w.normalize();
      const Matrix6 k_c = complementary_at(chain, q, w);
      Matrix6 numeric;
      for (Eigen::Index k = 0; k < 6; ++k) {
        const JointVector e = JointVector::Unit(k);
        const JointVector tau_plus =
            kinematics::jacobian_base(chain, q + kStep * e).transpose() * w;
        const JointVector tau_minus =
            kinematics::jacobian_base(chain, q - kStep * e).transpose() * w;
        numeric.col(k) = (tau_plus - tau_minus) / (2 * kStep);
      }
      const double error = (k_c - numeric).cwiseAbs().maxCoeff();
      // readme-tests: jacobian 1e-8 1
      const double tolerance = 1e-8 * std::max(chain.reach_m, 1.0);
      worst = std::max(worst, error / tolerance);
      ASSERT_LE(error, tolerance) << robot.name_view();
    }
  }
  std::printf("K_C vs finite differences: worst error %.2f of 1e-8 x max(reach, 1 m)\n", worst);
}

TEST(Cct, ComplementaryStiffnessIsSymmetricForAPureForce) {
  // tau = J_v^T f is the gradient of f . p(q), so K_C is its Hessian.
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(*find_ur_preset("ur16e"), chain).error,
            kinematics::ModelError::kNone);
  std::mt19937_64 rng(42);
  for (int n = 0; n < 500; ++n) {
    const JointVector q = test::random_posture(chain.model, rng);
    const Vector6 w = (Vector6() << 10, -40, 25, 0, 0, 0).finished();
    const Matrix6 k_c = complementary_at(chain, q, w);
    ASSERT_LE((k_c - k_c.transpose()).cwiseAbs().maxCoeff(), 1e-13 * k_c.cwiseAbs().maxCoeff());
  }
}

TEST(Cct, CompliancesEqualTheDefinitionAndTheConventionalOneWithoutLoad) {
  const RobotModel& robot = *find_ur_preset("ur5e");
  kinematics::Chain chain;
  ASSERT_EQ(kinematics::prepare_chain(robot, chain).error, kinematics::ModelError::kNone);
  std::mt19937_64 rng(43);
  for (int n = 0; n < 300; ++n) {
    const JointVector q = test::random_posture(robot, rng);
    const Jacobian j = kinematics::jacobian_base(chain, q);
    const Vector6 w = (Vector6() << 0, -50, 0, 1, 2, 3).finished();
    const Matrix6 k_c = complementary_at(chain, q, w);
    Matrix6 cct;
    ASSERT_TRUE(cct_compliance(j, robot.joint_stiffness(), k_c, cct));
    const Matrix6 effective = Matrix6(robot.joint_stiffness().asDiagonal()) - k_c;
    const Matrix6 reference = j * effective.inverse() * j.transpose();
    ASSERT_LE((cct - reference).cwiseAbs().maxCoeff(), 1e-12 * reference.cwiseAbs().maxCoeff());
    Matrix6 unloaded;
    ASSERT_TRUE(cct_compliance(j, robot.joint_stiffness(), Matrix6::Zero(), unloaded));
    const Matrix6 conventional = cartesian_compliance(j, robot.joint_stiffness());
    ASSERT_LE((unloaded - conventional).cwiseAbs().maxCoeff(),
              1e-13 * conventional.cwiseAbs().maxCoeff());
  }
}

TEST(Cct, KernelAppliesItAndKeepsCTimesKxEqualToIdentity) {
  Settings settings;
  settings.complementary_stiffness = true;
  Model model;
  ASSERT_TRUE(prepare_model(*find_ur_preset("ur5e"), settings, model).settings_valid);
  Model conventional_model;
  ASSERT_TRUE(
      prepare_model(*find_ur_preset("ur5e"), Settings{}, conventional_model).settings_valid);
  Workspace ws;
  Output out;
  Output conventional;
  const JointVector q = (JointVector() << 0.3, -1.0, 1.2, -0.7, 1.3, 0.2).finished();
  ASSERT_EQ(compute(model, ws, q, out), Status::kOk);
  ASSERT_EQ(compute(conventional_model, ws, q, conventional), Status::kOk);
  EXPECT_TRUE(out.flags & kFlagCctApplied);
  EXPECT_FALSE(conventional.flags & kFlagCctApplied);
  EXPECT_TRUE(out.flags & kFlagCartesianStiffnessValid);
  EXPECT_LE((out.compliance * out.cartesian_stiffness - Matrix6::Identity()).cwiseAbs().maxCoeff(),
            1e-9);
  EXPECT_LE((out.deflection - out.compliance * settings.working_wrench).cwiseAbs().maxCoeff(),
            1e-18);
  // 50 N against joints of 1e5 Nm/rad changes the compliance by a fraction of a percent at most.
  const double relative =
      (out.compliance - conventional.compliance).norm() / conventional.compliance.norm();
  EXPECT_GT(relative, 0);
  EXPECT_LT(relative, 1e-2);
}

TEST(Cct, LossOfPositiveDefinitenessFallsBackToTheConventionalComplianceAndFlags) {
  Settings settings;
  settings.complementary_stiffness = true;
  // The largest accepted load on joints a thousand times softer than the UR5e's: far beyond
  // their buckling load.
  settings.working_wrench << 0, 0, -kMaxWorkingForceN, 0, 0, 0;
  RobotModel soft = *find_ur_preset("ur5e");
  soft.set_joint_stiffness(soft.joint_stiffness() / 1000);
  Model model;
  ASSERT_TRUE(prepare_model(soft, settings, model).settings_valid);
  Settings plain = settings;
  plain.complementary_stiffness = false;
  Model plain_model;
  ASSERT_TRUE(prepare_model(soft, plain, plain_model).settings_valid);
  Workspace ws;
  Output out;
  Output reference;
  const JointVector q = (JointVector() << 0.3, -1.0, 1.2, -0.7, 1.3, 0.2).finished();
  (void)compute(model, ws, q, out);
  (void)compute(plain_model, ws, q, reference);
  EXPECT_TRUE(out.flags & kFlagCctNotPositiveDefinite);
  EXPECT_FALSE(out.flags & kFlagCctApplied);
  EXPECT_EQ(out.compliance, reference.compliance);
  EXPECT_TRUE(out.compliance.allFinite());
  EXPECT_TRUE(std::isfinite(out.working_stiffness_n_per_mm));
}

}  // namespace
}  // namespace stiffis::stiffness
