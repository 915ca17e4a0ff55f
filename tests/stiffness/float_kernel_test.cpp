// The kinematics and stiffness libraries compiled with STIFFIS_SCALAR=float (the Cortex-M4F
// build): the identities the double tests check, at tolerances derived from float's epsilon.
// readme-tests: float-kernel
//
// Every tolerance below is a multiple of eps = 2^-23 = 1.19e-7, scaled like its double
// counterpart (reach for positions, max |C| for C, the condition number for an inverse); each
// test prints its worst case as a fraction of its bound, so the margins are visible.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>
#include <type_traits>
#include <Eigen/Eigenvalues>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>
#include "prepared_model.h"

namespace stiffis::kinematics {
namespace {

static_assert(std::is_same_v<Scalar, float>, "this test is built with STIFFIS_SCALAR=float");

constexpr Scalar kEps = std::numeric_limits<Scalar>::epsilon();
constexpr int kPosturesPerPreset = 400;  // readme-tests: float-kernel 400

// Uniform in each joint's [min, max], in float (the tests/kinematics helper draws doubles).
JointVector random_posture(const RobotModel& model, std::mt19937_64& rng) {
  JointVector q;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const JointDh& joint = model.joints[static_cast<std::size_t>(i)];
    q(i) = std::uniform_real_distribution<Scalar>(joint.min_rad, joint.max_rad)(rng);
  }
  return q;
}

Chain chain_of(const RobotModel& model) {
  Chain chain;
  EXPECT_EQ(prepare_chain(model, chain).error, ModelError::kNone) << model.name_view();
  return chain;
}

// C = J K^-1 J^T: symmetric to the rounding of its 6-term sums (a few eps of max |C|), PSD to
// the rounding of a 6x6 float eigen-solve (~6 eps of its largest eigenvalue): 8 and 64 eps.
// (Double: 1e-15 and 1e-13 of max |C|.)
// readme-tests: float-kernel 8
constexpr Scalar kSymmetry = 8 * kEps;
// readme-tests: float-kernel 64
constexpr Scalar kSemiDefinite = 64 * kEps;
// C_t K_t = I: the adjugate inverse loses ~eps x condition number per entry of a 3-term product:
// 64 eps x condition number. (Double: 1e-13 x condition number.)
// readme-tests: float-kernel 64
constexpr Scalar kInverse = 64 * kEps;

TEST(FloatKernel, ComplianceIsSymmetricPsdAndTranslationalStiffnessItsInverse) {
  std::mt19937_64 rng(71);
  Scalar worst_symmetry = 0, worst_psd = 0, worst_inverse = 0;
  int inverses = 0;
  for (const RobotModel& robot : ur_presets()) {
    const stiffness::Model model = test::make_model(robot);
    stiffness::Workspace ws;
    stiffness::Output out;
    for (int n = 0; n < kPosturesPerPreset; ++n) {
      const JointVector q = random_posture(robot, rng);
      (void)stiffness::compute(model, ws, q, out);
      const Matrix6& c = out.compliance;
      const Scalar scale = c.cwiseAbs().maxCoeff();
      ASSERT_GT(scale, 0) << robot.name_view();
      const Scalar asymmetry = (c - c.transpose()).cwiseAbs().maxCoeff() / scale;
      ASSERT_LE(asymmetry, kSymmetry) << robot.name_view() << " posture " << n;
      const Scalar lowest = Eigen::SelfAdjointEigenSolver<Matrix6>(c).eigenvalues().minCoeff();
      ASSERT_GE(lowest, -kSemiDefinite * scale) << robot.name_view() << " posture " << n;
      worst_symmetry = std::max(worst_symmetry, asymmetry / kSymmetry);
      worst_psd = std::max(worst_psd, -lowest / (kSemiDefinite * scale));
      if (out.flags & stiffness::kFlagTranslationalSingular) continue;
      const Scalar error =
          (out.translational_compliance * out.translational_stiffness - Matrix3::Identity())
              .cwiseAbs()
              .maxCoeff();
      ASSERT_LE(error, kInverse * out.condition_number) << robot.name_view() << " posture " << n;
      worst_inverse = std::max(worst_inverse, error / (kInverse * out.condition_number));
      ++inverses;
    }
  }
  EXPECT_GT(inverses, 7 * kPosturesPerPreset / 2);  // most random postures are regular
  std::printf("float C: symmetry %.3f, PSD %.3f, C_t K_t = I %.3f of the bounds (%d inverses)\n",
              static_cast<double>(worst_symmetry), static_cast<double>(worst_psd),
              static_cast<double>(worst_inverse), inverses);
}

// FK of every IK solution reproduces the pose. A float pose is exact to a few eps x reach; the
// solution's angles carry that amplified by the conditioning, but its FK residual stays at the
// rounding of the IK's arguments (clamped within precision::kIkBoundary = 64 eps) and of two FK
// passes of a few eps each: 128 eps (1.5e-5) x reach in position and 128 eps in rotation.
// (Double: 1e-10.)
// readme-tests: float-kernel 128
constexpr Scalar kRoundTrip = 128 * kEps;

TEST(FloatKernel, ForwardKinematicsOfEveryIkSolutionIsThePose) {
  std::mt19937_64 rng(72);
  Scalar worst = 0;
  int solutions = 0;
  int own_branch_found = 0;
  for (const RobotModel& robot : ur_presets()) {
    const Chain chain = chain_of(robot);
    ASSERT_TRUE(chain.ur_structure) << robot.name_view();
    for (int n = 0; n < kPosturesPerPreset; ++n) {
      const JointVector q = random_posture(robot, rng);
      const Pose pose = forward_kinematics(chain, q);
      IkSolutions ik;
      ASSERT_EQ(solve_ur_ik(chain, pose, q, ik), IkStatus::kOk) << robot.name_view() << " " << n;
      bool own = false;
      for (std::uint8_t s = 0; s < ik.count; ++s) {
        const Pose back = forward_kinematics(chain, ik.solution[s].q_rad);
        const Scalar position =
            (back.translation_m - pose.translation_m).cwiseAbs().maxCoeff() / chain.reach_m;
        const Scalar rotation = (back.rotation - pose.rotation).norm();
        ASSERT_LE(position, kRoundTrip) << robot.name_view() << " posture " << n;
        ASSERT_LE(rotation, kRoundTrip) << robot.name_view() << " posture " << n;
        worst = std::max(worst, std::max(position, rotation) / kRoundTrip);
        own = own || ik.solution[s].branch == ur_ik_branch_of(chain, q);
        ++solutions;
      }
      own_branch_found += own ? 1 : 0;
    }
  }
  // The posture's own branch is among the solutions, except where the float rounding of a
  // near-singular posture moves it across a branch boundary (rare: at most 1 in 100 here).
  EXPECT_GE(own_branch_found, 7 * kPosturesPerPreset * 99 / 100);
  std::printf("float FK(IK(pose)): worst %.3f of 128 eps (%d solutions, own branch %d of %d)\n",
              static_cast<double>(worst), solutions, own_branch_found, 7 * kPosturesPerPreset);
}

// Central differences in float: step h = 2^-8 rad (3.9e-3, near cbrt(eps), the step where the
// truncation h^2/6 |f'''| <= 2.5e-6 x reach meets the rounding eps |f| / h = 3.1e-5 x reach),
// exact in binary so q +- h is rounded only once. Bound: 1e-4 x max(reach, 1 m), three times
// their sum. (Double: h = 1e-7, bound 1e-8.)
constexpr Scalar kStep = Scalar(1) / 256;
// readme-tests: float-kernel 1e-4
constexpr Scalar kFdTolerance = Scalar(1e-4);

TEST(FloatKernel, JacobianMatchesCentralDifferencesOfForwardKinematics) {
  std::mt19937_64 rng(73);
  Scalar worst = 0;
  for (const RobotModel& robot : ur_presets()) {
    const Chain chain = chain_of(robot);
    const Scalar bound =
        kFdTolerance * std::max(chain.reach_m, Scalar(1));  // readme-tests: float-kernel 1
    for (int n = 0; n < kPosturesPerPreset / 4; ++n) {
      const JointVector q = random_posture(robot, rng);
      const Jacobian jacobian = jacobian_base(chain, q);
      const Pose at = forward_kinematics(chain, q);
      for (Eigen::Index i = 0; i < 6; ++i) {
        JointVector plus = q, minus = q;
        plus(i) += kStep;
        minus(i) -= kStep;
        const Pose a = forward_kinematics(chain, plus);
        const Pose b = forward_kinematics(chain, minus);
        Vector6 numeric;
        numeric.head<3>() = (a.translation_m - b.translation_m) / (2 * kStep);
        // The angular velocity: the skew part of dR/dq R^T.
        const Matrix3 w = (a.rotation - b.rotation) / (2 * kStep) * at.rotation.transpose();
        numeric.tail<3>() = Vector3(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1)) / 2;
        const Scalar error = (jacobian.col(i) - numeric).cwiseAbs().maxCoeff();
        ASSERT_LE(error, bound) << robot.name_view() << " posture " << n << " joint " << i;
        worst = std::max(worst, error / bound);
      }
    }
  }
  std::printf("float J vs central differences: worst %.3f of 1e-4 x max(reach, 1 m)\n",
              static_cast<double>(worst));
}

}  // namespace
}  // namespace stiffis::kinematics
