// The Jacobian and its closed-form derivative against finite differences of the forward
// kinematics, J q_dot against the differentiated pose, and the UR determinant factorisation
// against the numeric determinant.
//
// Finite-difference tolerance: central differences with step h = 1e-7 have truncation error
// h^2/6 |f'''| <= 2e-15 x reach and rounding error ~ eps |f| / h = 2.2e-16 / 1e-7 x reach
// = 2.2e-9 x reach. The bound used, 1e-8 x max(reach, 1 m), is ~5x that; a wrong term in J or
// dJ/dq is off by O(reach), seven orders above it.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <Eigen/LU>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/kinematics/ur_singularity.h>
#include "allocation_counter.h"
#include "random_postures.h"

namespace stiffis::kinematics {
namespace {

constexpr double kStep = 1e-7;         // readme-tests: jacobian 1e-7
constexpr double kFdTolerance = 1e-8;  // readme-tests: jacobian 1e-8

// vee(dR R^T): the angular velocity whose skew matrix is dR/dt R^T.
Vector3 angular_velocity(const Matrix3& rotation_plus, const Matrix3& rotation_minus,
                         const Matrix3& rotation, double step) {
  const Matrix3 skew = (rotation_plus - rotation_minus) / (2 * step) * rotation.transpose();
  return Vector3(skew(2, 1) - skew(1, 2), skew(0, 2) - skew(2, 0), skew(1, 0) - skew(0, 1)) / 2;
}

// The twist of the end frame along joint-space direction `direction`, from differentiated FK.
// q +- h d are rounded to doubles, each joint by up to half an ulp of q (4.4e-16 near 2 pi),
// which moves the quotient by up to 4.4e-9 x reach per moving joint whatever its speed: six
// joints at once could reach 2.7e-8 x reach, which a bound scaled by the speeds used to hide.
// `stepped`, if given, receives the direction actually stepped, (q_plus - q_minus) / 2h (the
// subtraction is exact), along which J is then compared.
Vector6 differentiated_twist(const Chain& chain, const JointVector& q, const JointVector& direction,
                             JointVector* stepped = nullptr) {
  const JointVector q_plus = q + kStep * direction;
  const JointVector q_minus = q - kStep * direction;
  if (stepped != nullptr) *stepped = (q_plus - q_minus) / (2 * kStep);
  const Pose plus = forward_kinematics(chain, q_plus);
  const Pose minus = forward_kinematics(chain, q_minus);
  const Pose here = forward_kinematics(chain, q);
  Vector6 twist;
  twist.head<3>() = (plus.translation_m - minus.translation_m) / (2 * kStep);
  twist.tail<3>() = angular_velocity(plus.rotation, minus.rotation, here.rotation, kStep);
  return twist;
}

std::vector<RobotModel> arms_under_test() {
  std::vector<RobotModel> arms(ur_presets().begin(), ur_presets().end());
  RobotModel tooled = *find_ur_preset("ur5e");
  tooled.has_tool = true;
  tooled.tool = test::typical_tool();
  arms.push_back(tooled);
  std::mt19937_64 rng(11);
  for (int i = 0; i < 3; ++i) arms.push_back(test::random_arm(rng));
  return arms;
}

double tolerance_for(const Chain& chain) {
  return kFdTolerance * std::max(chain.reach_m, 1.0);  // readme-tests: jacobian 1
}

TEST(Jacobian, EveryColumnMatchesFiniteDifferenceOfForwardKinematics) {
  std::mt19937_64 rng(5);
  for (const RobotModel& model : arms_under_test()) {
    Chain chain;
    ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
    for (int n = 0; n < 300; ++n) {
      const JointVector q = test::random_posture(model, rng);
      const Jacobian jacobian = jacobian_base(chain, q);
      for (Eigen::Index i = 0; i < 6; ++i) {
        const Vector6 numeric = differentiated_twist(chain, q, JointVector::Unit(i));
        ASSERT_LE((jacobian.col(i) - numeric).cwiseAbs().maxCoeff(), tolerance_for(chain))
            << model.name_view() << " column " << i + 1;
      }
    }
  }
}

TEST(Jacobian, TimesJointVelocityIsTheSpatialVelocityOfTheEndFrame) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> rate(-3.14, 3.14);  // rad/s, up to UR's 180 deg/s
  double worst = 0;
  for (const RobotModel& model : arms_under_test()) {
    Chain chain;
    ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
    for (int n = 0; n < 300; ++n) {
      const JointVector q = test::random_posture(model, rng);
      JointVector q_dot;
      for (Eigen::Index i = 0; i < 6; ++i) q_dot(i) = rate(rng);
      JointVector stepped;
      const Vector6 numeric = differentiated_twist(chain, q, q_dot, &stepped);
      const Vector6 twist = jacobian_base(chain, q) * stepped;
      const double error = (twist - numeric).cwiseAbs().maxCoeff();
      worst = std::max(worst, error / tolerance_for(chain));
      // The same bound as one column: the difference quotient's rounding, eps |p| / h, does
      // not grow with the speed; J q_dot's own rounding (eps |J| |q_dot|) is 1e-14 of reach.
      ASSERT_LE(error, tolerance_for(chain)) << model.name_view();
    }
  }
  std::printf("J q_dot vs differentiated FK: worst error %.2f of 1e-8 x max(reach, 1 m)\n", worst);
}

TEST(Jacobian, EndFrameVariantIsTheBaseTwistRotatedIntoTheEndFrame) {
  Chain chain;
  RobotModel model = *find_ur_preset("ur5e");
  model.has_tool = true;
  model.tool = test::typical_tool();
  ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  std::mt19937_64 rng(8);
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::random_posture(model, rng);
    const Pose pose = forward_kinematics(chain, q);
    const Jacobian base = jacobian_base(chain, q);
    const Jacobian end = jacobian_end_frame(chain, q);
    // Rotating back with R gives the base-frame Jacobian again.
    Jacobian back;
    back.topRows<3>() = pose.rotation * end.topRows<3>();
    back.bottomRows<3>() = pose.rotation * end.bottomRows<3>();
    ASSERT_LE((back - base).cwiseAbs().maxCoeff(), 1e-14 * chain.reach_m * 10);
  }
}

TEST(JacobianDerivative, ClosedFormMatchesFiniteDifferenceOfTheJacobian) {
  std::mt19937_64 rng(9);
  for (const RobotModel& model : arms_under_test()) {
    Chain chain;
    ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
    for (int n = 0; n < 200; ++n) {
      const JointVector q = test::random_posture(model, rng);
      JointFrames frames;
      joint_frames(chain, q, frames);
      std::array<Jacobian, kJointCount> derivative;
      jacobian_derivative(frames, derivative);
      for (Eigen::Index k = 0; k < 6; ++k) {
        const JointVector e = JointVector::Unit(k);
        const Jacobian numeric =
            (jacobian_base(chain, q + kStep * e) - jacobian_base(chain, q - kStep * e)) /
            (2 * kStep);
        ASSERT_LE((derivative[static_cast<std::size_t>(k)] - numeric).cwiseAbs().maxCoeff(),
                  tolerance_for(chain))
            << model.name_view() << " d/dq" << k + 1;
      }
    }
  }
}

TEST(JacobianDerivative, DerivativeOfAColumnByItsOwnJointHasNoAngularPart) {
  Chain chain;
  ASSERT_EQ(prepare_chain(*find_ur_preset("ur3e"), chain).error, ModelError::kNone);
  JointFrames frames;
  joint_frames(chain, (JointVector() << 0.1, -1.2, 0.9, -0.4, 1.1, 0.3).finished(), frames);
  std::array<Jacobian, kJointCount> derivative;
  jacobian_derivative(frames, derivative);
  for (Eigen::Index k = 0; k < 6; ++k) {
    // A joint's own axis does not move with its angle; nor does any earlier axis.
    for (Eigen::Index i = 0; i <= k; ++i) {
      EXPECT_EQ((derivative[static_cast<std::size_t>(k)].block<3, 1>(3, i).norm()), 0.0);
    }
  }
}

TEST(Singularity, UrDeterminantFormulaEqualsTheNumericDeterminant) {
  std::mt19937_64 rng(10);
  for (const RobotModel& model : ur_presets()) {
    Chain chain;
    ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
    ASSERT_TRUE(chain.ur_structure) << model.name_view();
    for (int n = 0; n < 2000; ++n) {
      const JointVector q = test::random_posture(model, rng);
      const Jacobian jacobian = jacobian_base(chain, q);
      const SingularityReport report = singularity_report(chain, q, jacobian, {});
      const double numeric = Eigen::PartialPivLU<Jacobian>(jacobian).determinant();
      // LU of a matrix with entries <= reach: det error ~ 6! eps reach^3.
      // readme-tests: identities 1e-13
      ASSERT_NEAR(report.determinant, numeric, 1e-13 * std::pow(chain.reach_m, 3))
          << model.name_view();
      EXPECT_TRUE(report.closed_form);
      JointFrames frames;
      joint_frames(chain, q, frames);
      const SingularityReport reused = singularity_report(chain, frames, jacobian, {});
      ASSERT_NEAR(reused.determinant, report.determinant, 1e-15);
    }
  }
}

TEST(Singularity, ToolDoesNotChangeTheDeterminant) {
  RobotModel model = *find_ur_preset("ur5e");
  model.has_tool = true;
  model.tool = test::typical_tool();
  Chain chain;
  ASSERT_EQ(prepare_chain(model, chain).error, ModelError::kNone);
  EXPECT_TRUE(chain.ur_structure);
  std::mt19937_64 rng(12);
  for (int n = 0; n < 500; ++n) {
    const JointVector q = test::random_posture(model, rng);
    const Jacobian jacobian = jacobian_base(chain, q);
    const double numeric = Eigen::PartialPivLU<Jacobian>(jacobian).determinant();
    ASSERT_NEAR(singularity_report(chain, q, jacobian, {}).determinant, numeric, 1e-13);
  }
}

TEST(Singularity, FlagsEachFactorBelowItsThreshold) {
  Chain chain;
  ASSERT_EQ(prepare_chain(*find_ur_preset("ur5e"), chain).error, ModelError::kNone);
  const JointVector regular = (JointVector() << 0.3, -1.0, 1.2, -0.7, 1.3, 0.2).finished();
  const auto report_at = [&](const JointVector& q) {
    return singularity_report(chain, q, jacobian_base(chain, q), {});
  };
  EXPECT_EQ(report_at(regular).flags, 0);
  JointVector elbow = regular;
  elbow(2) = 0.01;
  EXPECT_EQ(report_at(elbow).flags, kSingularElbow);
  JointVector wrist = regular;
  wrist(4) = -0.02;
  EXPECT_EQ(report_at(wrist).flags, kSingularWrist);
  // Just under the 10 mm shoulder threshold, away from the other two: solve the radius for q4.
  const auto& j = chain.model.joints;
  JointVector shoulder = regular;
  shoulder(1) = -1.5;  // upper arm and forearm near vertical: a2 c2 + a3 c23 = -0.058 m
  shoulder(2) = 3.0;
  const double c2 = std::cos(shoulder(1)), c23 = std::cos(shoulder(1) + shoulder(2));
  const double target = 0.005;  // m
  const double s234 = (target - j[1].a_m * c2 - j[2].a_m * c23) / j[4].d_m;
  ASSERT_LE(std::abs(s234), 1.0);
  shoulder(3) = std::asin(s234) - shoulder(1) - shoulder(2);
  const SingularityReport report = report_at(shoulder);
  EXPECT_NEAR(report.shoulder_radius_m, target, 1e-12);
  EXPECT_EQ(report.flags, kSingularShoulder);
}

TEST(Singularity, GeneralArmUsesTheNormalisedNumericDeterminant) {
  std::mt19937_64 rng(13);
  Chain chain;
  ASSERT_EQ(prepare_chain(test::random_arm(rng), chain).error, ModelError::kNone);
  const JointVector q = test::random_posture(chain.model, rng);
  const Jacobian jacobian = jacobian_base(chain, q);
  const SingularityReport report = singularity_report(chain, q, jacobian, {});
  EXPECT_FALSE(report.closed_form);
  EXPECT_DOUBLE_EQ(report.determinant, Eigen::PartialPivLU<Jacobian>(jacobian).determinant());
  EXPECT_DOUBLE_EQ(report.normalized_determinant,
                   std::abs(report.determinant) / std::pow(chain.reach_m, 3));
  SingularityThresholds strict;
  strict.normalized_determinant = 2 * report.normalized_determinant;
  EXPECT_EQ(singularity_report(chain, q, jacobian, strict).flags, kSingularDeterminant);
}

TEST(Jacobian, DerivativeAndFramesAllocateNothing) {
  Chain chain;
  ASSERT_EQ(prepare_chain(*find_ur_preset("ur5e"), chain).error, ModelError::kNone);
  const JointVector q = (JointVector() << 0.3, -1.0, 1.2, -0.7, 1.3, 0.2).finished();
  JointFrames frames;
  std::array<Jacobian, kJointCount> derivative;
  test::AllocationScope scope;
  joint_frames(chain, q, frames);
  jacobian_derivative(frames, derivative);
  const Jacobian end = jacobian_end_frame(chain, q);
  const SingularityReport report = singularity_report(chain, q, end, {});
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(report.determinant + derivative[0](0, 0)));
}

}  // namespace
}  // namespace stiffis::kinematics
