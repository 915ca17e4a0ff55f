#include <stiffis/calibration/link_parameters.h>
#include <stiffis/stiffness/link_compliance.h>

#include <cmath>

namespace stiffis::calibration {

bool uses_default_link_pattern(const kinematics::RobotModel& robot, std::size_t link) {
  return robot.links[link].kind == kinematics::LinkComplianceKind::kRigid;
}

kinematics::BeamSection default_link_beam(const kinematics::RobotModel& robot, std::size_t link,
                                          double bending_rigidity_nm2) {
  const kinematics::JointDh& joint = robot.joints[link];
  kinematics::BeamSection beam;
  beam.length_m = std::hypot(joint.a_m, joint.d_m);
  beam.axial_rigidity_n = kinematics::kInfinitelyRigid;
  beam.torsional_rigidity_nm2 = bending_rigidity_nm2 / (1 + kDefaultPoissonRatio);
  beam.bending_rigidity_1_nm2 = bending_rigidity_nm2;
  beam.bending_rigidity_2_nm2 = bending_rigidity_nm2;
  return beam;
}

kinematics::Matrix6 link_pattern(const kinematics::RobotModel& robot, std::size_t link) {
  const kinematics::JointDh& joint = robot.joints[link];
  if (!uses_default_link_pattern(robot, link)) {
    return stiffness::link_frame_compliance(joint, robot.links[link]);
  }
  // Same 1 nm as validate_robot_model's beam-axis check.
  if (std::abs(joint.a_m) + std::abs(joint.d_m) < 1e-9) return kinematics::Matrix6::Zero();
  kinematics::LinkCompliance beam;
  beam.kind = kinematics::LinkComplianceKind::kBeam;
  beam.beam = default_link_beam(robot, link, 1.0);
  return stiffness::link_frame_compliance(joint, beam);
}

kinematics::LinkCompliance scaled_link(const kinematics::RobotModel& robot, std::size_t link,
                                       double scale) {
  kinematics::LinkCompliance out;
  if (!(scale > 0)) return out;
  const kinematics::LinkCompliance& own = robot.links[link];
  switch (own.kind) {
    case kinematics::LinkComplianceKind::kRigid:
      out.kind = kinematics::LinkComplianceKind::kBeam;
      out.beam = default_link_beam(robot, link, 1.0 / scale);
      break;
    case kinematics::LinkComplianceKind::kBeam:
      out = own;
      // kInfinitelyRigid / scale stays kInfinitelyRigid.
      out.beam.axial_rigidity_n /= scale;
      out.beam.torsional_rigidity_nm2 /= scale;
      out.beam.bending_rigidity_1_nm2 /= scale;
      out.beam.bending_rigidity_2_nm2 /= scale;
      break;
    case kinematics::LinkComplianceKind::kMatrix:
      out = own;
      out.matrix *= scale;
      break;
  }
  return out;
}

}  // namespace stiffis::calibration
