// Link compliance (virtual-joint method): the end deflection against finite differences of the
// forward kinematics with each link's distal frame perturbed by its own deflection, the one-link
// arm against the closed-form cantilever, the 6x6's symmetry and semi-definiteness, and a model
// without link compliance running the joint-only kernel unchanged. (Zero heap with links:
// kernel_test.cpp and eigen_no_malloc_test.cpp.)

#include <stiffis/stiffness/link_compliance.h>

#include <gtest/gtest.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "prepared_model.h"
#include "random_postures.h"

namespace stiffis::stiffness {
namespace {

using kinematics::BeamSection;
using kinematics::LinkComplianceKind;
using kinematics::RobotModel;

using test::make_model;

// The part of the kernel's compliance that the links add: C - J K^-1 J^T.
Matrix6 link_part(const Model& model, const JointVector& q) {
  Workspace ws;
  Output out;
  EXPECT_NE(compute(model, ws, q, out), Status::kRejectedNotFinite);
  return out.compliance - cartesian_compliance(out.jacobian, model.chain.model.joint_stiffness());
}

// The end point's twist when link i's distal frame is moved by the small twist `delta` (frame i
// axes, at its origin): the rest of the chain rides on it. Central differences of the forward
// kinematics (link_poses and forward_kinematics, not the kernel's own rotations or transforms).
Vector6 end_motion_by_finite_differences(const kinematics::Chain& chain, const JointVector& q,
                                         std::size_t link, const Vector6& delta, double step) {
  std::array<kinematics::Pose, 6> frames;
  kinematics::link_poses(chain, q, frames);
  const kinematics::Pose end = kinematics::forward_kinematics(chain, q);
  const kinematics::Pose& frame = frames[link];
  // frame -> end, constant while the link deforms.
  const kinematics::Pose rest{
      frame.rotation.transpose() * end.rotation,
      frame.rotation.transpose() * (end.translation_m - frame.translation_m)};
  auto moved = [&](double h) {
    const Vector3 w = delta.tail<3>() * h;
    kinematics::Pose perturbation;
    if (w.norm() > 0) perturbation.rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).matrix();
    perturbation.translation_m = delta.head<3>() * h;
    return frame * perturbation * rest;
  };
  const kinematics::Pose plus = moved(step);
  const kinematics::Pose minus = moved(-step);
  const Eigen::AngleAxisd turn(plus.rotation * minus.rotation.transpose());
  Vector6 twist;
  twist.head<3>() = (plus.translation_m - minus.translation_m) / (2 * step);
  twist.tail<3>() = turn.axis() * turn.angle() / (2 * step);
  return twist;
}

TEST(LinkCompliance, EndDeflectionMatchesFiniteDifferencesOfEachLinksDeformation) {
  std::mt19937_64 rng(61);
  int links_checked = 0;
  for (int arm = 0; arm < 40; ++arm) {  // readme-tests: link-compliance 40
    RobotModel robot =
        arm < 7 ? kinematics::ur_presets()[static_cast<std::size_t>(arm)] : test::random_arm(rng);
    if (arm % 2 == 1) {
      robot.has_tool = true;
      robot.tool = test::typical_tool();
    }
    test::add_random_link_compliance(robot, rng);
    const Model model = make_model(robot);
    const JointVector q = test::random_posture(robot, rng);
    std::uniform_real_distribution<double> unit(-1, 1);
    const Vector6 w(50 * unit(rng), 50 * unit(rng), 50 * unit(rng), 5 * unit(rng), 5 * unit(rng),
                    5 * unit(rng));
    // Statics, independently of the kernel: the wrench on link i's tip, in frame i's axes, is
    // the end wrench moved to frame i's origin; its deflection is C_i times it.
    std::array<kinematics::Pose, 6> frames;
    kinematics::link_poses(model.chain, q, frames);
    const Vector3 end = kinematics::forward_kinematics(model.chain, q).translation_m;
    Vector6 expected = Vector6::Zero();
    for (std::size_t i = 0; i < 6; ++i) {
      if (robot.links[i].kind == LinkComplianceKind::kRigid) continue;
      const Matrix3& r = frames[i].rotation;
      const Vector3 arm_m = end - frames[i].translation_m;
      Vector6 wrench_i;
      wrench_i.head<3>() = r.transpose() * w.head<3>();
      wrench_i.tail<3>() = r.transpose() * (w.tail<3>() + arm_m.cross(w.head<3>()));
      const Vector6 deflection_i = model.links.in_link_frame[i] * wrench_i;
      // Step: the deformation scaled to ~1e-5 m or rad, where central differences are exact
      // to ~1e-10 and rounding costs ~1e-11 of the result.
      const double size = deflection_i.cwiseAbs().maxCoeff();
      expected += end_motion_by_finite_differences(model.chain, q, i, deflection_i, 1e-5 / size);
      ++links_checked;
    }
    const Vector6 kernel = link_part(model, q) * w;
    // 1e-7 relative: the differences' truncation (~1e-10) and J K^-1 J^T's rounding subtracted
    // from the total (joint part up to ~1e3 x the link part: ~1e-13 x 1e3), with margin.
    const double scale = expected.cwiseAbs().maxCoeff() + 1e-300;
    // readme-tests: link-compliance 1e-7
    EXPECT_LE((kernel - expected).cwiseAbs().maxCoeff() / scale, 1e-7) << "arm " << arm;
  }
  EXPECT_GT(links_checked, 60);
}

// A one-link arm: only link 1 has a length (a1 = L along x_1, alpha 0), so the end point is link
// 1's tip; its beam axes are t = x_1, b1 = z_1, b2 = t x b1 = -y_1.
TEST(LinkCompliance, OneLinkArmDeflectsAsTheClosedFormCantilever) {
  constexpr double L = 0.6, EA = 3e8, GJ = 4e4, EI1 = 7e4, EI2 = 9e4;
  RobotModel robot;
  robot.set_name("one_link");
  robot.joints[0].a_m = L;
  for (auto& joint : robot.joints)
    joint.stiffness_nm_per_rad = kinematics::kMaxJointStiffnessNmPerRad;
  robot.links[0].kind = LinkComplianceKind::kBeam;
  robot.links[0].beam = BeamSection{L, EA, GJ, EI1, EI2};
  const Model model = make_model(robot);
  for (const double q1 : {0.0, 0.7, -2.1}) {
    JointVector q = JointVector::Zero();
    q(0) = q1;
    q(3) = 0.4;  // the zero-length wrist turns the end frame, not the tip point
    const Matrix6 c = link_part(model, q);
    const Vector3 t(std::cos(q1), std::sin(q1), 0);
    const Vector3 b1 = Vector3::UnitZ();
    const Vector3 b2 = t.cross(b1);
    const double f = 50, moment = 5;
    auto deflection = [&](const Vector3& force, const Vector3& torque) {
      Vector6 w;
      w << force, torque;
      return Vector6(c * w);
    };
    // Exact formulas; 1e-12 relative covers the rotations' rounding.
    const Vector6 bend_2 = deflection(f * b1, Vector3::Zero());  // along b1: bends about b2
    // readme-tests: link-compliance 1e-12
    EXPECT_NEAR(bend_2.head<3>().dot(b1), f * L * L * L / (3 * EI2), 1e-12 * f * L * L * L / EI2);
    EXPECT_NEAR(bend_2.tail<3>().dot(b2), f * L * L / (2 * EI2), 1e-12 * f * L * L / EI2);
    const Vector6 bend_1 = deflection(f * b2, Vector3::Zero());  // along b2: bends about b1
    EXPECT_NEAR(bend_1.head<3>().dot(b2), f * L * L * L / (3 * EI1), 1e-12 * f * L * L * L / EI1);
    EXPECT_NEAR(bend_1.tail<3>().dot(b1), -f * L * L / (2 * EI1), 1e-12 * f * L * L / EI1);
    const Vector6 axial = deflection(f * t, Vector3::Zero());
    EXPECT_NEAR(axial.head<3>().dot(t), f * L / EA, 1e-12 * f * L / EA);
    EXPECT_NEAR(axial.tail<3>().norm(), 0, 1e-12 * f * L / EA);
    const Vector6 torsion = deflection(Vector3::Zero(), moment * t);
    EXPECT_NEAR(torsion.tail<3>().dot(t), moment * L / GJ, 1e-12 * moment * L / GJ);
    EXPECT_NEAR(torsion.head<3>().norm(), 0, 1e-12 * moment * L / GJ);
    const Vector6 end_moment = deflection(Vector3::Zero(), moment * b1);
    EXPECT_NEAR(end_moment.tail<3>().dot(b1), moment * L / EI1, 1e-12 * moment * L / EI1);
  }
}

TEST(LinkCompliance, EveryLinkTermIsSymmetricPositiveSemidefinite) {
  std::mt19937_64 rng(62);
  for (int n = 0; n < 200; ++n) {  // readme-tests: link-compliance 200
    RobotModel robot = test::random_arm(rng);
    test::add_random_link_compliance(robot, rng);
    const Model model = make_model(robot);
    const Matrix6 c = link_part(model, test::random_posture(robot, rng));
    // Every D C D^T with C = C^T is symmetric: the block form keeps it so to rounding.
    EXPECT_LE((c - c.transpose()).cwiseAbs().maxCoeff(), 1e-15 * c.cwiseAbs().maxCoeff() + 1e-300);
    const Eigen::SelfAdjointEigenSolver<Matrix6> eigen(c, Eigen::EigenvaluesOnly);
    EXPECT_GE(eigen.eigenvalues().minCoeff(), -1e-12 * eigen.eigenvalues().cwiseAbs().maxCoeff());
  }
}

TEST(LinkCompliance, BeamInItsLinkFrameIsTheCantileverRotatedOntoTheLink) {
  kinematics::JointDh joint;
  joint.a_m = 0.2;
  joint.d_m = 0.3;
  joint.alpha_rad = 0.9;
  const Matrix3 axes = beam_axes(joint);
  EXPECT_LE((axes.transpose() * axes - Matrix3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(axes.determinant(), 1, 1e-15);
  // t: from frame i-1's origin to frame i's, in frame i: (a, d sin alpha, d cos alpha).
  const Vector3 link(0.2, 0.3 * std::sin(0.9), 0.3 * std::cos(0.9));
  EXPECT_LE((axes.col(0) - link.normalized()).norm(), 1e-15);
  // b1: in the plane of t and z_i, perpendicular to t, on z_i's side.
  EXPECT_NEAR(axes.col(1).dot(link.normalized().cross(Vector3::UnitZ())), 0, 1e-15);
  EXPECT_GT(axes.col(1).z(), 0);
}

TEST(LinkCompliance, ModelWithoutLinksRunsTheJointOnlyKernelAndZeroMatricesAddExactlyNothing) {
  RobotModel rigid = *kinematics::find_ur_preset("ur5e");
  RobotModel zero = rigid;
  for (auto& link : zero.links) {
    link.kind = LinkComplianceKind::kMatrix;
    link.matrix.setZero();
  }
  const Model a = make_model(rigid);
  const Model b = make_model(zero);
  EXPECT_EQ(a.links.compliant_mask, 0);
  EXPECT_EQ(b.links.compliant_mask, 0x3F);
  std::mt19937_64 rng(63);
  for (int n = 0; n < 200; ++n) {
    const JointVector q = test::random_posture(rigid, rng);
    Workspace ws;
    Output x, y;
    (void)compute(a, ws, q, x);
    (void)compute(b, ws, q, y);
    // Bit for bit: the link path adds +0 to each entry (or a -0 that leaves x unchanged).
    EXPECT_EQ(x.compliance, y.compliance);
    EXPECT_EQ(x.deflection, y.deflection);
    EXPECT_EQ(x.working_stiffness_n_per_mm, y.working_stiffness_n_per_mm);
    // And the joint-only compliance is exactly J K^-1 J^T.
    EXPECT_EQ(x.compliance, cartesian_compliance(x.jacobian, rigid.joint_stiffness()));
  }
}

}  // namespace
}  // namespace stiffis::stiffness
