#pragma once
// Reproducible random joint vectors and arms for the kinematics/stiffness tests.

#include <cmath>
#include <random>
#include <Eigen/Geometry>

#include <stiffis/kinematics/robot_model.h>

namespace stiffis::test {

/// Uniform in each joint's [min, max] of `model`, from a fixed-seed generator.
inline kinematics::JointVector random_posture(const kinematics::RobotModel& model,
                                              std::mt19937_64& rng) {
  kinematics::JointVector q;
  for (Eigen::Index i = 0; i < 6; ++i) {
    const auto& joint = model.joints[static_cast<std::size_t>(i)];
    std::uniform_real_distribution<double> angle(joint.min_rad, joint.max_rad);
    q(i) = angle(rng);
  }
  return q;
}

/// A general 6R arm (no UR structure): random DH values within +-0.5 m / +-pi, random offsets.
inline kinematics::RobotModel random_arm(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> length(-0.5, 0.5);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_real_distribution<double> stiffness(1e4, 1e6);
  kinematics::RobotModel model;
  model.set_name("random");
  for (auto& joint : model.joints) {
    joint.a_m = length(rng);
    joint.d_m = length(rng);
    joint.alpha_rad = angle(rng);
    joint.theta_offset_rad = angle(rng);
    joint.stiffness_nm_per_rad = stiffness(rng);
  }
  return model;
}

/// Gives each link of `model` at random no compliance, a beam (rigidities of a UR-sized aluminium
/// tube, EA 1e8 N, GJ and EI 1e5 N m^2, each within a decade, sometimes `rigid`) or an explicit
/// PSD matrix L L^T of a size between 1e-8 and 1e-6 (SI), sometimes of rank 3.
inline void add_random_link_compliance(kinematics::RobotModel& model, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> kind(0, 2);
  std::uniform_real_distribution<double> decade(-1, 1);
  std::uniform_real_distribution<double> unit(-1, 1);
  auto around = [&](double value) { return value * std::pow(10.0, decade(rng)); };
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    kinematics::LinkCompliance& link = model.links[i];
    const auto& joint = model.joints[i];
    const int k = kind(rng);
    if (k == 1 && std::abs(joint.a_m) + std::abs(joint.d_m) > 1e-3) {
      link.kind = kinematics::LinkComplianceKind::kBeam;
      link.beam.length_m = 0.05 + std::abs(joint.a_m) + std::abs(joint.d_m);
      link.beam.axial_rigidity_n = unit(rng) > 0.6 ? kinematics::kInfinitelyRigid : around(1e8);
      link.beam.torsional_rigidity_nm2 = around(1e5);
      link.beam.bending_rigidity_1_nm2 = around(1e5);
      link.beam.bending_rigidity_2_nm2 = around(1e5);
    } else if (k == 2) {
      Eigen::Matrix<double, 6, 6> l;
      for (Eigen::Index r = 0; r < 6; ++r)
        for (Eigen::Index c = 0; c < 6; ++c) l(r, c) = unit(rng);
      if (unit(rng) > 0.5) l.rightCols<3>().setZero();  // rank 3: semi-definite
      link.kind = kinematics::LinkComplianceKind::kMatrix;
      link.matrix = l * l.transpose() * around(1e-7);
      link.matrix = 0.5 * (link.matrix + link.matrix.transpose()).eval();
    } else {
      link.kind = kinematics::LinkComplianceKind::kRigid;
    }
  }
}

/// A tool 0.05 m off the flange along z with a 10/20/30 deg roll/pitch/yaw, a typical gripper.
inline kinematics::Pose typical_tool() {
  kinematics::Pose tool;
  tool.rotation = (Eigen::AngleAxisd(0.5236, kinematics::Vector3::UnitZ()) *
                   Eigen::AngleAxisd(0.3491, kinematics::Vector3::UnitY()) *
                   Eigen::AngleAxisd(0.1745, kinematics::Vector3::UnitX()))
                      .toRotationMatrix();
  tool.translation_m = kinematics::Vector3(0.01, -0.02, 0.05);
  return tool;
}

}  // namespace stiffis::test
