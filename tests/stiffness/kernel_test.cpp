// The stiffness kernel end to end: every output against an independent computation from its
// definition, the identities of the compliance model, near-singular sweeps, input rejection
// that keeps the last good output, and zero heap over 10,000 random postures (also with link
// compliance on every link).

#include <gtest/gtest.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>

#include <limits>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "allocation_counter.h"
#include "prepared_model.h"
#include "random_postures.h"

namespace stiffis::stiffness {
namespace {

using kinematics::find_ur_preset;
using kinematics::RobotModel;

using test::make_model;

const JointVector kRegular = (JointVector() << 0.3, -1.0, 1.2, -0.7, 1.3, 0.2).finished();

bool all_finite(const Output& o) {
  return o.pose.rotation.allFinite() && o.pose.translation_m.allFinite() &&
         o.jacobian.allFinite() && o.compliance.allFinite() &&
         o.translational_compliance.allFinite() && o.translational_stiffness.allFinite() &&
         o.cartesian_stiffness.allFinite() && o.deflection.allFinite() &&
         std::isfinite(o.deflection_mm) && std::isfinite(o.working_stiffness_n_per_mm) &&
         std::isfinite(o.force_direction_stiffness_n_per_mm) &&
         std::isfinite(o.normal_stiffness_n_per_mm) && std::isfinite(o.min_stiffness_n_per_mm) &&
         std::isfinite(o.max_stiffness_n_per_mm) && o.compliance_eigenvalues.allFinite() &&
         std::isfinite(o.condition_number) && std::isfinite(o.manipulability) &&
         std::isfinite(o.singularity.elbow_sin) && std::isfinite(o.singularity.wrist_sin) &&
         std::isfinite(o.singularity.shoulder_radius_m) &&
         std::isfinite(o.singularity.determinant) &&
         std::isfinite(o.singularity.normalized_determinant);
}

// Field by field (memcmp would also compare padding, which a copy need not preserve).
bool same_output(const Output& a, const Output& b) {
  return a.pose.rotation == b.pose.rotation && a.pose.translation_m == b.pose.translation_m &&
         a.jacobian == b.jacobian && a.compliance == b.compliance &&
         a.translational_compliance == b.translational_compliance &&
         a.translational_stiffness == b.translational_stiffness &&
         a.cartesian_stiffness == b.cartesian_stiffness && a.deflection == b.deflection &&
         a.deflection_mm == b.deflection_mm &&
         a.working_stiffness_n_per_mm == b.working_stiffness_n_per_mm &&
         a.force_direction_stiffness_n_per_mm == b.force_direction_stiffness_n_per_mm &&
         a.normal_stiffness_n_per_mm == b.normal_stiffness_n_per_mm &&
         a.min_stiffness_n_per_mm == b.min_stiffness_n_per_mm &&
         a.max_stiffness_n_per_mm == b.max_stiffness_n_per_mm &&
         a.compliance_eigenvalues == b.compliance_eigenvalues &&
         a.condition_number == b.condition_number && a.manipulability == b.manipulability &&
         a.singularity.determinant == b.singularity.determinant &&
         a.singularity.shoulder_radius_m == b.singularity.shoulder_radius_m &&
         a.singularity.flags == b.singularity.flags && a.flags == b.flags;
}

// The eigenvalues the kernel reports (Eigen's computeDirect) are the roots of
// det(C_t - lambda I), ascending: the three invariants of the cubic (trace, sum of principal 2x2
// minors, determinant) and the polynomial's residual at each root, relative to |C_t|'s scale.
void expect_roots_of_characteristic_polynomial(const Output& out) {
  const Matrix3& c = out.translational_compliance;
  const Vector3& lambda = out.compliance_eigenvalues;
  EXPECT_LE(lambda(0), lambda(1));
  EXPECT_LE(lambda(1), lambda(2));
  const double scale = c.cwiseAbs().maxCoeff();
  const double minors = c(0, 0) * c(1, 1) - c(0, 1) * c(1, 0) + c(0, 0) * c(2, 2) -
                        c(0, 2) * c(2, 0) + c(1, 1) * c(2, 2) - c(1, 2) * c(2, 1);
  EXPECT_NEAR(lambda.sum(), c.trace(), 1e-14 * scale);  // readme-tests: identities 1e-14
  EXPECT_NEAR(lambda(0) * lambda(1) + lambda(0) * lambda(2) + lambda(1) * lambda(2), minors,
              1e-14 * scale * scale);
  EXPECT_NEAR(lambda.prod(), c.determinant(), 1e-14 * scale * scale * scale);
  for (int k = 0; k < 3; ++k) {
    const double p = (c - lambda(k) * Matrix3::Identity()).determinant();
    EXPECT_LE(std::abs(p), 1e-14 * scale * scale * scale) << "root " << k;
  }
}

TEST(Kernel, EveryOutputMatchesItsDefinition) {
  Settings settings;
  settings.surface_normal = Vector3(1, 2, 2);  // normalised by prepare_model to (1, 2, 2)/3
  for (const RobotModel& robot : kinematics::ur_presets()) {
    const Model model = make_model(robot, settings);
    Workspace ws;
    Output out;
    std::mt19937_64 rng(31);
    for (int n = 0; n < 500; ++n) {
      const JointVector q = test::random_posture(robot, rng);
      const Status status = compute(model, ws, q, out);
      ASSERT_TRUE(status == Status::kOk || status == Status::kNearSingular);
      ASSERT_TRUE(all_finite(out));
      const kinematics::Jacobian j = kinematics::jacobian_base(model.chain, q);
      EXPECT_EQ(out.jacobian, j);
      // C from its definition with an explicit inverse of K_theta.
      const Matrix6 k_inverse = robot.joint_stiffness().asDiagonal().inverse();
      const Matrix6 c = j * k_inverse * j.transpose();
      const double c_scale = c.cwiseAbs().maxCoeff();
      ASSERT_LE((out.compliance - c).cwiseAbs().maxCoeff(), 1e-14 * c_scale);
      const Matrix3 ct = c.topLeftCorner<3, 3>();
      const Vector6 dx = c * settings.working_wrench;
      EXPECT_NEAR(out.deflection_mm, dx.head<3>().norm() * 1e3, 1e-12 * out.deflection_mm);
      const Vector3 f = settings.working_wrench.head<3>();
      const double k_work = f.norm() / (dx.head<3>().norm() * 1e3);
      EXPECT_NEAR(out.working_stiffness_n_per_mm, k_work, 1e-12 * k_work);
      const Vector3 u = f.normalized();
      const double k_f = 1e-3 / u.dot(ct * u);
      EXPECT_NEAR(out.force_direction_stiffness_n_per_mm, k_f, 1e-12 * k_f);
      const Vector3 normal = Vector3(1, 2, 2) / 3;
      const double k_n = 1e-3 / normal.dot(ct * normal);
      EXPECT_NEAR(out.normal_stiffness_n_per_mm, k_n, 1e-12 * k_n);
      const Vector3 lambda = Eigen::SelfAdjointEigenSolver<Matrix3>(ct).eigenvalues();
      EXPECT_NEAR(out.min_stiffness_n_per_mm, 1e-3 / lambda(2), 1e-11 * 1e-3 / lambda(2));
      expect_roots_of_characteristic_polynomial(out);
      if (!(out.flags & kFlagTranslationalSingular)) {
        EXPECT_NEAR(out.max_stiffness_n_per_mm, 1e-3 / lambda(0), 1e-9 * 1e-3 / lambda(0));
        const double cond = ct.norm() * ct.inverse().norm() / 3;
        EXPECT_NEAR(out.condition_number, cond, 1e-9 * cond);
        EXPECT_GE(out.condition_number, 1.0 - 1e-12);
      }
      // Rayleigh quotient bounds: directional stiffness lies between min and max.
      EXPECT_LE(out.min_stiffness_n_per_mm, out.force_direction_stiffness_n_per_mm * (1 + 1e-9));
      EXPECT_LE(out.force_direction_stiffness_n_per_mm, out.max_stiffness_n_per_mm * (1 + 1e-9));
      // |dp| >= u.dp = F u^T C_t u, so the working stiffness never exceeds k_F.
      EXPECT_LE(out.working_stiffness_n_per_mm,
                out.force_direction_stiffness_n_per_mm * (1 + 1e-12));
      const Eigen::Matrix<double, 3, 6> jv = j.topRows<3>();
      const double manipulability = std::sqrt(std::max(0.0, (jv * jv.transpose()).determinant()));
      EXPECT_NEAR(out.manipulability, manipulability, 1e-12 * std::pow(model.chain.reach_m, 3));
      EXPECT_EQ(out.pose.translation_m,
                kinematics::forward_kinematics(model.chain, q).translation_m);
    }
  }
}

TEST(Kernel, ComplianceIdentities) {
  const Model model = make_model(*find_ur_preset("ur5e"));
  Workspace ws;
  Output out;
  std::mt19937_64 rng(32);
  int checked_kx = 0;
  for (int n = 0; n < 3000; ++n) {
    const JointVector q = test::random_posture(model.chain.model, rng);
    const Status status = compute(model, ws, q, out);
    const Matrix6& c = out.compliance;
    // Symmetric (to rounding) and positive semi-definite.
    ASSERT_LE((c - c.transpose()).cwiseAbs().maxCoeff(), 1e-15 * c.cwiseAbs().maxCoeff());
    const auto lambda = Eigen::SelfAdjointEigenSolver<Matrix6>(c).eigenvalues();
    ASSERT_GE(lambda.minCoeff(), -1e-13 * lambda.maxCoeff());
    // C_t K_t = I: the adjugate inverse loses ~eps x condition number.
    if (!(out.flags & kFlagTranslationalSingular)) {
      const double cond = out.condition_number;
      ASSERT_LE((out.translational_compliance * out.translational_stiffness - Matrix3::Identity())
                    .cwiseAbs()
                    .maxCoeff(),
                1e-14 * cond * 10);
    }
    // C K_X = I where K_X is computed (away from singularities); error ~ eps cond(J)^2.
    if (out.flags & kFlagCartesianStiffnessValid) {
      ASSERT_EQ(status, Status::kOk);
      const double cond_j = Eigen::JacobiSVD<Matrix6>(out.jacobian).singularValues()(0) /
                            Eigen::JacobiSVD<Matrix6>(out.jacobian).singularValues()(5);
      ASSERT_LE((c * out.cartesian_stiffness - Matrix6::Identity()).cwiseAbs().maxCoeff(),
                1e-14 * cond_j * cond_j * 100);
      // ... and it is J^-T K_theta J^-1, computed here the textbook way.
      const Matrix6 j_inverse = out.jacobian.inverse();
      const Matrix6 k_x = j_inverse.transpose() *
                          Matrix6(model.chain.model.joint_stiffness().asDiagonal()) * j_inverse;
      ASSERT_LE((out.cartesian_stiffness - k_x).cwiseAbs().maxCoeff(),
                1e-14 * cond_j * cond_j * 100 * k_x.cwiseAbs().maxCoeff());
      ++checked_kx;
    } else {
      ASSERT_EQ(status, Status::kNearSingular);
    }
  }
  EXPECT_GT(checked_kx, 2000);  // most random postures are regular
}

TEST(Kernel, ComplianceScalesAsTheInverseOfJointStiffness) {
  RobotModel robot = *find_ur_preset("ur10e");
  const Model base = make_model(robot);
  robot.set_joint_stiffness(robot.joint_stiffness() * 4);
  const Model stiffer = make_model(robot);
  Workspace ws;
  Output a;
  Output b;
  std::mt19937_64 rng(33);
  for (int n = 0; n < 500; ++n) {
    const JointVector q = test::random_posture(robot, rng);
    (void)compute(base, ws, q, a);
    (void)compute(stiffer, ws, q, b);
    ASSERT_LE((a.compliance - 4 * b.compliance).cwiseAbs().maxCoeff(),
              1e-15 * a.compliance.cwiseAbs().maxCoeff());
    ASSERT_NEAR(a.deflection_mm, 4 * b.deflection_mm, 1e-13 * a.deflection_mm);
    ASSERT_NEAR(4 * a.working_stiffness_n_per_mm, b.working_stiffness_n_per_mm,
                1e-13 * b.working_stiffness_n_per_mm);
  }
  // One joint at a time: C = sum_i J_i J_i^T / k_i, so softening joint i adds exactly its term.
  RobotModel one = *find_ur_preset("ur10e");
  one.joints[1].stiffness_nm_per_rad /= 2;
  const Model softer_shoulder = make_model(one);
  (void)compute(base, ws, kRegular, a);
  (void)compute(softer_shoulder, ws, kRegular, b);
  const Vector6 j2 = a.jacobian.col(1);
  const Matrix6 expected_increase =
      j2 * j2.transpose() / (robot.joints[1].stiffness_nm_per_rad / 4);
  EXPECT_LE((b.compliance - a.compliance - expected_increase).cwiseAbs().maxCoeff(),
            1e-15 * b.compliance.cwiseAbs().maxCoeff());
}

TEST(Kernel, DefaultLoadIsTheStudys50NewtonsAlongBaseMinusY) {
  const Settings settings;
  EXPECT_EQ(settings.working_wrench, (Vector6() << 0, -50, 0, 0, 0, 0).finished());
  const Model model = make_model(*find_ur_preset("ur5e"), settings);
  EXPECT_EQ(model.force_n, 50);
  EXPECT_EQ(model.force_direction, Vector3(0, -1, 0));
  EXPECT_TRUE(settings.cartesian_stiffness);
  EXPECT_FALSE(settings.complementary_stiffness);
}

// With the CCT on, its compliance must be the one in use near a singularity too: K_theta - K_C
// depends on dJ/dq and the load, not on J's rank, so under the study's 50 N it stays positive
// definite and a fallback to the conventional compliance would hide a CCT path that broke there.
void expect_flagged_and_finite(const Model& model, const JointVector& q, std::uint8_t flag) {
  Workspace ws;
  Output out;
  const Status status = compute(model, ws, q, out);
  ASSERT_EQ(status, Status::kNearSingular) << q.transpose();
  EXPECT_TRUE(all_finite(out)) << q.transpose();
  EXPECT_TRUE(out.flags & kFlagNearSingular);
  EXPECT_TRUE(out.singularity.flags & flag) << q.transpose();
  if (model.settings.complementary_stiffness) {
    EXPECT_TRUE(out.flags & kFlagCctApplied) << q.transpose();
    EXPECT_FALSE(out.flags & kFlagCctNotPositiveDefinite) << q.transpose();
  } else {
    EXPECT_FALSE(out.flags & (kFlagCctApplied | kFlagCctNotPositiveDefinite)) << q.transpose();
  }
  EXPECT_FALSE(out.flags & kFlagCartesianStiffnessValid);
  EXPECT_GE(out.condition_number, 1.0 - 1e-12);
  EXPECT_GT(out.min_stiffness_n_per_mm, 0);
  EXPECT_LE(out.min_stiffness_n_per_mm, out.max_stiffness_n_per_mm);
  EXPECT_LE(out.max_stiffness_n_per_mm, kMaxReportedStiffnessNPerMm);
  EXPECT_EQ(ws.near_singular, 1u);
}

// Steps towards a singular value: 1e-2 .. 1e-16 and exactly 0, from both sides.
std::vector<double> approach() {
  std::vector<double> steps{0.0};               // readme-tests: near-singular 0
  for (double e = 1e-2; e >= 1e-16; e /= 10) {  // readme-tests: near-singular 1e-2
    steps.push_back(e);
    steps.push_back(-e);
  }
  return steps;
}

// Every sweep runs with the conventional compliance and with the CCT.
Model sweep_model(const RobotModel& robot, bool cct) {
  Settings settings;
  settings.complementary_stiffness = cct;
  return make_model(robot, settings);
}

TEST(KernelSingular, ElbowSweepQ3ToZeroAndPi) {
  for (bool cct : {false, true}) {
    SCOPED_TRACE(cct ? "CCT on" : "CCT off");
    for (const RobotModel& robot : kinematics::ur_presets()) {
      const Model model = sweep_model(robot, cct);
      for (double base : {0.0, 3.141592653589793}) {
        for (double e : approach()) {
          JointVector q = kRegular;
          q(2) = base + e;
          expect_flagged_and_finite(model, q, kinematics::kSingularElbow);
        }
      }
    }
  }
}

TEST(KernelSingular, WristSweepQ5ToZero) {
  for (bool cct : {false, true}) {
    SCOPED_TRACE(cct ? "CCT on" : "CCT off");
    for (const RobotModel& robot : kinematics::ur_presets()) {
      const Model model = sweep_model(robot, cct);
      for (double e : approach()) {
        JointVector q = kRegular;
        q(4) = e;
        expect_flagged_and_finite(model, q, kinematics::kSingularWrist);
      }
    }
  }
}

TEST(KernelSingular, ShoulderSweepRadiusToZero) {
  for (bool cct : {false, true}) {
    SCOPED_TRACE(cct ? "CCT on" : "CCT off");
    for (const RobotModel& robot : kinematics::ur_presets()) {
      const Model model = sweep_model(robot, cct);
      const auto& j = robot.joints;
      for (double e : approach()) {
        const double target = e / 2;  // m; from 5 mm (threshold 10 mm) to exactly 0
        JointVector q = kRegular;
        q(1) = -1.5;
        q(2) = 3.0;
        const double s234 =
            (target - j[1].a_m * std::cos(q(1)) - j[2].a_m * std::cos(q(1) + q(2))) / j[4].d_m;
        ASSERT_LE(std::abs(s234), 1.0) << robot.name_view();
        q(3) = std::asin(s234) - q(1) - q(2);
        expect_flagged_and_finite(model, q, kinematics::kSingularShoulder);
      }
    }
  }
}

TEST(KernelSingular, AllThreeAtOnceAndTheStretchedZeroPose) {
  for (bool cct : {false, true}) {
    SCOPED_TRACE(cct ? "CCT on" : "CCT off");
    const Model model = sweep_model(*find_ur_preset("ur5e"), cct);
    expect_flagged_and_finite(model, JointVector::Zero(),
                              kinematics::kSingularElbow | kinematics::kSingularWrist);
    JointVector q = JointVector::Zero();
    q(1) = -1.5707963267948966;
    q(2) = 3.141592653589793;  // forearm folded back onto the upper arm
    expect_flagged_and_finite(model, q, kinematics::kSingularElbow | kinematics::kSingularWrist);
  }
}

TEST(KernelSingular, ThresholdsAreSettings) {
  Settings settings;
  settings.singularity.wrist_sin = 0.5;
  const Model model = make_model(*find_ur_preset("ur5e"), settings);
  JointVector q = kRegular;
  q(4) = 0.4;  // sin 0.4 = 0.39 < 0.5
  expect_flagged_and_finite(model, q, kinematics::kSingularWrist);
  const Model default_model = make_model(*find_ur_preset("ur5e"));
  Workspace ws;
  Output out;
  EXPECT_EQ(compute(default_model, ws, q, out), Status::kOk);
  EXPECT_TRUE(out.flags & kFlagCartesianStiffnessValid);
}

TEST(KernelInput, NotFiniteAndOutOfLimitAnglesAreRejectedAndTheLastOutputKept) {
  RobotModel robot = *find_ur_preset("ur5e");
  robot.joints[3].min_rad = -1;
  robot.joints[3].max_rad = 1;
  const Model model = make_model(robot);
  Workspace ws;
  Output out;
  ASSERT_EQ(compute(model, ws, kRegular, out), Status::kOk);
  Output good = out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::uint32_t expected_not_finite = 0;
  for (Eigen::Index i = 0; i < 6; ++i) {
    for (double bad : {nan, inf, -inf}) {
      JointVector q = kRegular;
      q(i) = bad;
      EXPECT_EQ(compute(model, ws, q, out), Status::kRejectedNotFinite);
      ++expected_not_finite;
      EXPECT_EQ(ws.last_rejected_joint, i + 1);
      EXPECT_TRUE(same_output(out, good)) << "output changed on rejection";
      std::uint8_t joint = 0;
      EXPECT_EQ(check_joint_angles(model, q, joint), Status::kRejectedNotFinite);
      EXPECT_EQ(joint, i + 1);
    }
  }
  EXPECT_EQ(ws.rejected_not_finite, expected_not_finite);
  JointVector q = kRegular;
  q(3) = 1.0000001;
  EXPECT_EQ(compute(model, ws, q, out), Status::kRejectedOutOfLimits);
  EXPECT_EQ(ws.last_rejected_joint, 4);
  q(3) = -1.5;
  EXPECT_EQ(compute(model, ws, q, out), Status::kRejectedOutOfLimits);
  q = kRegular;
  q(0) = 7.0;  // beyond the preset's +2 pi
  EXPECT_EQ(compute(model, ws, q, out), Status::kRejectedOutOfLimits);
  EXPECT_EQ(ws.last_rejected_joint, 1);
  EXPECT_EQ(ws.rejected_out_of_limits, 3u);
  EXPECT_TRUE(same_output(out, good));
  // Exactly on a limit is accepted; NaN wins over a simultaneous limit violation.
  q = kRegular;
  q(3) = 1.0;
  EXPECT_EQ(compute(model, ws, q, out), Status::kOk);
  q(0) = 9;
  q(5) = nan;
  EXPECT_EQ(compute(model, ws, q, out), Status::kRejectedNotFinite);
  EXPECT_EQ(ws.last_rejected_joint, 6);
  EXPECT_EQ(ws.accepted, 2u);
  EXPECT_STREQ(to_string(Status::kRejectedOutOfLimits), "rejected: joint angle out of limits");
}

TEST(KernelInput, PrepareModelRejectsBadSettingsAndLeavesTheModelUntouched) {
  Model model = make_model(*find_ur_preset("ur3"));
  const double reach = model.chain.reach_m;
  Settings bad;
  bad.working_wrench(2) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(prepare_model(*find_ur_preset("ur10"), bad, model).settings_valid);
  bad = Settings{};
  bad.surface_normal = Vector3::Zero();
  EXPECT_FALSE(prepare_model(*find_ur_preset("ur10"), bad, model).settings_valid);
  bad = Settings{};
  bad.singularity.elbow_sin = -1;
  EXPECT_FALSE(prepare_model(*find_ur_preset("ur10"), bad, model).settings_valid);
  RobotModel broken = *find_ur_preset("ur10");
  broken.joints[2].stiffness_nm_per_rad = -5;
  const ModelStatus status = prepare_model(broken, Settings{}, model);
  EXPECT_EQ(status.robot.error, kinematics::ModelError::kStiffnessOutOfRange);
  EXPECT_EQ(status.robot.joint, 3);
  EXPECT_EQ(model.chain.reach_m, reach);
  EXPECT_EQ(model.chain.model.name_view(), "ur3");
}

TEST(Kernel, ZeroForceAndPureMomentAreFlaggedNotDividedByZero) {
  Settings settings;
  settings.working_wrench << 0, 0, 0, 0, 0, 5;  // 5 N m about z, no force
  const Model model = make_model(*find_ur_preset("ur5e"), settings);
  Workspace ws;
  Output out;
  EXPECT_EQ(compute(model, ws, kRegular, out), Status::kOk);
  EXPECT_TRUE(out.flags & kFlagNoWorkingForce);
  EXPECT_EQ(out.working_stiffness_n_per_mm, 0);
  EXPECT_EQ(out.force_direction_stiffness_n_per_mm, 0);
  EXPECT_GT(out.deflection_mm, 0);  // a moment still deflects the flange
  EXPECT_TRUE(all_finite(out));
}

// Issue 9 item 7: a finite but absurd wrench overflowed |F| (1e300: deflection inf, stiffness
// capped at 1e12) or underflowed it (1e-300: "no force" with dx non-zero). Each bound is held at
// and just past its edge, and the reason is named.
TEST(KernelInput, WrenchMagnitudesOutsideTheStatedBoundsAreRefusedByName) {
  const RobotModel& robot = *find_ur_preset("ur5e");
  struct Case {
    Vector6 wrench;
    SettingsError error;
  };
  const Case cases[] = {
      {(Vector6() << 1e300, 0, 0, 0, 0, 0).finished(), SettingsError::kForceOutOfRange},
      {(Vector6() << 1e-300, 0, 0, 0, 0, 0).finished(), SettingsError::kForceOutOfRange},
      {(Vector6() << 0, 0, 1.0000001e6, 0, 0, 0).finished(), SettingsError::kForceOutOfRange},
      {(Vector6() << 0, 9.9e-7, 0, 0, 0, 0).finished(), SettingsError::kForceOutOfRange},
      {(Vector6() << 8e5, 8e5, 0, 0, 0, 0).finished(), SettingsError::kForceOutOfRange},
      {(Vector6() << 0, -50, 0, 0, 0, 1e300).finished(), SettingsError::kMomentOutOfRange},
      {(Vector6() << 0, -50, 0, 1.0000001e6, 0, 0).finished(), SettingsError::kMomentOutOfRange},
      {(Vector6() << 1e6, 0, 0, 0, 0, 1e6).finished(), SettingsError::kNone},
      {(Vector6() << 0, 0, -1e-6, 0, 0, 0).finished(), SettingsError::kNone},
      {(Vector6() << 0, 0, 0, 0, 0, 1e-300).finished(), SettingsError::kNone},
  };
  for (const Case& c : cases) {
    Settings settings;
    settings.working_wrench = c.wrench;
    Model model;
    const ModelStatus status = prepare_model(robot, settings, model);
    EXPECT_EQ(status.settings_error, c.error) << c.wrench.transpose();
    EXPECT_EQ(status.settings_valid, c.error == SettingsError::kNone) << c.wrench.transpose();
  }
  EXPECT_STREQ(to_string(SettingsError::kForceOutOfRange),
               "|force| must be 0 or within [1e-6, 1e6] N");
}

// |F| and the normal are scaled by their largest component before the norm is taken: the
// stiffness along a direction does not depend on how long the vector naming it is.
TEST(Kernel, HugeAndTinyVectorsGiveTheSameStiffnessAsUnitOnes) {
  const RobotModel& robot = *find_ur_preset("ur5e");
  Settings unit;
  unit.working_wrench << 1, 0, 0, 0, 0, 0;
  unit.surface_normal = Vector3(1, 1, 0);
  const Model reference = make_model(robot, unit);
  Workspace ws;
  Output expected;
  ASSERT_EQ(compute(reference, ws, kRegular, expected), Status::kOk);
  for (const double scale : {1e-300, 1e300}) {
    Settings settings = unit;
    settings.surface_normal *= scale;
    const Model model = make_model(robot, settings);
    Output out;
    ASSERT_EQ(compute(model, ws, kRegular, out), Status::kOk);
    EXPECT_NEAR(out.normal_stiffness_n_per_mm, expected.normal_stiffness_n_per_mm,
                1e-12 * expected.normal_stiffness_n_per_mm)
        << scale;
  }
  for (const double force_n : {kMinWorkingForceN, kMaxWorkingForceN}) {
    Settings settings = unit;
    settings.working_wrench(0) = force_n;
    const Model model = make_model(robot, settings);
    Output out;
    ASSERT_EQ(compute(model, ws, kRegular, out), Status::kOk);
    EXPECT_EQ(out.flags & kFlagNoWorkingForce, 0u) << force_n;
    EXPECT_NEAR(out.working_stiffness_n_per_mm, expected.working_stiffness_n_per_mm,
                1e-12 * expected.working_stiffness_n_per_mm)
        << force_n;
    EXPECT_NEAR(out.deflection_mm, expected.deflection_mm * force_n,
                1e-12 * expected.deflection_mm * force_n);
  }
}

// "Every output finite" over extreme but accepted inputs: random arms whose links, tool offsets
// and joint stiffnesses sit at the stated bounds (or 0), loads at both force bounds, normals of
// 1e+-300, and postures both random and on the singular configurations.
TEST(KernelProperty, EveryOutputIsFiniteAtTheEdgesOfTheAcceptedBounds) {
  std::mt19937_64 rng(97);
  const double lengths[] = {0, kinematics::kMaxLinkLengthM, -kinematics::kMaxLinkLengthM, 1e-9,
                            0.4};
  const double stiffnesses[] = {kinematics::kMinJointStiffnessNmPerRad,
                                kinematics::kMaxJointStiffnessNmPerRad, 1e5};
  const double forces[] = {kMinWorkingForceN, kMaxWorkingForceN, 0};
  const double normals[] = {1e-300, 1e300, 1};
  std::uniform_int_distribution<std::size_t> pick(0, 1000);
  std::uniform_real_distribution<double> angle(-3.2, 3.2);
  std::size_t accepted = 0;
  for (int arm = 0; arm < 300; ++arm) {
    RobotModel robot = arm % 2 == 0 ? *find_ur_preset("ur5e") : test::random_arm(rng);
    for (auto& joint : robot.joints) {
      joint.a_m = lengths[pick(rng) % std::size(lengths)];
      joint.d_m = lengths[pick(rng) % std::size(lengths)];
      joint.stiffness_nm_per_rad = stiffnesses[pick(rng) % std::size(stiffnesses)];
    }
    robot.has_tool = arm % 3 == 0;
    robot.tool.translation_m =
        Vector3(lengths[pick(rng) % std::size(lengths)], lengths[pick(rng) % std::size(lengths)],
                lengths[pick(rng) % std::size(lengths)]);
    Settings settings;
    const double f = forces[pick(rng) % std::size(forces)];
    // |(0.6, -0.8, 0)| rounds to either side of 1: a hair inside keeps each bound's edge.
    const double inside = f == kMaxWorkingForceN ? 1 - 1e-12 : 1 + 1e-12;
    settings.working_wrench << 0.6 * f * inside, -0.8 * f * inside, 0, 0, 0,
        arm % 5 == 0 ? kMaxWorkingMomentNm : 0;
    settings.surface_normal = Vector3(1, -1, 0.5) * normals[pick(rng) % std::size(normals)];
    settings.complementary_stiffness = arm % 4 == 1;
    const Model model = make_model(robot, settings);
    Workspace ws;
    for (int n = 0; n < 40; ++n) {
      JointVector q;
      for (Eigen::Index i = 0; i < 6; ++i) q(i) = angle(rng);
      if (n % 4 == 0) q(2) = 0;  // elbow stretched
      if (n % 4 == 1) q(4) = 0;  // wrist aligned
      if (n == 2) q.setZero();
      Output out;
      const Status status = compute(model, ws, q, out);
      ASSERT_TRUE(status == Status::kOk || status == Status::kNearSingular);
      ++accepted;
      ASSERT_TRUE(all_finite(out))
          << "arm " << arm << " posture " << n << " force " << f << " q " << q.transpose();
    }
  }
  EXPECT_EQ(accepted, 300u * 40u);
}

TEST(Kernel, ZeroHeapOverTenThousandRandomPosturesWithAndWithoutCctAndLinks) {
  RobotModel with_links = *find_ur_preset("ur5e");
  for (std::size_t i = 0; i < 6; ++i) {  // every link compliant: the most link work
    with_links.links[i].kind = kinematics::LinkComplianceKind::kBeam;
    with_links.links[i].beam = kinematics::BeamSection{0.3, 1e8, 8e4, 1e5, 1e5};
  }
  for (int variant = 0; variant < 4; ++variant) {
    const bool cct = variant % 2 == 1;
    Settings settings;
    settings.complementary_stiffness = cct;
    const Model model = make_model(variant < 2 ? *find_ur_preset("ur5e") : with_links, settings);
    std::mt19937_64 rng(34);
    std::vector<JointVector> postures;
    // With links 2,000: the link path has no data-dependent branch, and ASan runs this test
    // about 300 times slower than release.
    const int count = variant < 2 ? 10000 : 2000;  // readme-tests: zero-heap 10,000
    for (int n = 0; n < count; ++n)
      postures.push_back(test::random_posture(model.chain.model, rng));
    postures.push_back(JointVector::Zero());  // singular
    postures.push_back(JointVector::Constant(std::numeric_limits<double>::quiet_NaN()));
    Workspace ws;
    Output out;
    double sink = 0;
    test::AllocationScope scope;
    for (const JointVector& q : postures) {
      (void)compute(model, ws, q, out);
      sink += out.working_stiffness_n_per_mm;
    }
    EXPECT_EQ(scope.count(), 0u);
    EXPECT_TRUE(std::isfinite(sink));
    EXPECT_EQ(ws.accepted, static_cast<std::uint32_t>(count + 1));
    EXPECT_EQ(ws.rejected_not_finite, 1u);
  }
}

TEST(Kernel, ToolMovesTheReferencePointToTheTcp) {
  RobotModel robot = *find_ur_preset("ur5e");
  robot.has_tool = true;
  robot.tool.translation_m = Vector3(0, 0, 0.2);  // 200 mm along the flange z
  const Model with_tool = make_model(robot);
  const Model flange = make_model(*find_ur_preset("ur5e"));
  Workspace ws;
  Output a;
  Output b;
  (void)compute(flange, ws, kRegular, a);
  (void)compute(with_tool, ws, kRegular, b);
  const Vector3 offset = a.pose.rotation * Vector3(0, 0, 0.2);
  EXPECT_LE((b.pose.translation_m - a.pose.translation_m - offset).norm(), 1e-15);
  // v_tcp = v_flange + w x offset: the TCP's linear Jacobian rows from the flange's.
  for (Eigen::Index i = 0; i < 6; ++i) {
    const Vector3 w = a.jacobian.block<3, 1>(3, i);
    const Vector3 expected = a.jacobian.block<3, 1>(0, i) + w.cross(offset);
    EXPECT_LE((b.jacobian.block<3, 1>(0, i) - expected).norm(), 1e-15);
  }
}

}  // namespace
}  // namespace stiffis::stiffness
