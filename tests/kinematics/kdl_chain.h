#pragma once
// A RobotModel as a KDL::Chain (one RotZ segment per DH joint, the tool as a fixed segment), for
// the tests that use Orocos KDL as the anchor.

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>

#include <stiffis/kinematics/robot_model.h>

namespace stiffis::test {

inline KDL::Chain kdl_chain(const kinematics::RobotModel& model) {
  KDL::Chain chain;
  for (const kinematics::JointDh& j : model.joints) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(j.a_m, j.alpha_rad, j.d_m, j.theta_offset_rad)));
  }
  if (model.has_tool) {
    const kinematics::Matrix3& r = model.tool.rotation;
    const kinematics::Vector3& t = model.tool.translation_m;
    const KDL::Frame tool(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2),
                                        r(2, 0), r(2, 1), r(2, 2)),
                          KDL::Vector(t.x(), t.y(), t.z()));
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), tool));
  }
  return chain;
}

}  // namespace stiffis::test
