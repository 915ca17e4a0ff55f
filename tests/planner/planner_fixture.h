#pragma once
// The arm the planner tests run on: the ur5e preset with a spindle-like tool whose TCP is offset
// from the flange axis, so a rotation about the tool axis really changes the arm's posture.

#include <Eigen/Geometry>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>

namespace stiffis::test {

/// ur5e with a tool 150 mm off the flange axis and 100 mm out (tool z parallel to flange z), or
/// with no tool (end frame = flange).
inline stiffness::Model planner_test_model(bool with_tool = true) {
  kinematics::RobotModel robot = *kinematics::find_ur_preset("ur5e");
  robot.has_tool = with_tool;
  robot.tool = kinematics::Pose{};
  robot.tool.translation_m = kinematics::Vector3(0.15, 0.0, 0.10);
  stiffness::Model model;
  (void)stiffness::prepare_model(robot, stiffness::Settings{}, model);
  return model;
}

/// A regular elbow-up posture of the ur5e (rad), far from every singularity.
inline kinematics::JointVector planner_test_posture() {
  kinematics::JointVector q;
  q << 0.3, -1.0, 1.2, -1.6, -1.2, 0.4;
  return q;
}

/// pose * Rz(phi), written independently of the planner's own rotation.
inline kinematics::Pose turned_about_z(const kinematics::Pose& pose, double phi) {
  return kinematics::Pose{
      pose.rotation * Eigen::AngleAxisd(phi, kinematics::Vector3::UnitZ()).toRotationMatrix(),
      pose.translation_m};
}

/// Largest difference of two poses: max(|dp| in m, |dR| entries).
inline double pose_distance(const kinematics::Pose& a, const kinematics::Pose& b) {
  return std::max((a.translation_m - b.translation_m).cwiseAbs().maxCoeff(),
                  (a.rotation - b.rotation).cwiseAbs().maxCoeff());
}

}  // namespace stiffis::test
