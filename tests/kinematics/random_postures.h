#pragma once
// Reproducible random joint vectors and arms for the kinematics/stiffness tests.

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
