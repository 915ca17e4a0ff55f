#include <stiffis/kinematics/chain.h>

#include <cmath>
#include <numbers>

#include <stiffis/kinematics/precision.h>

namespace stiffis::kinematics {
namespace {

bool near(Scalar value, Scalar target) {
  return std::abs(value - target) <= precision::kUrStructure;
}

bool has_ur_structure(const RobotModel& model) {
  constexpr Scalar kHalfPi = std::numbers::pi_v<Scalar> / 2;
  const Scalar alpha[kJointCount] = {kHalfPi, 0, 0, kHalfPi, -kHalfPi, 0};
  const auto& j = model.joints;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (!near(j[i].alpha_rad, alpha[i]) || !near(j[i].theta_offset_rad, 0)) return false;
  }
  return near(j[0].a_m, 0) && near(j[3].a_m, 0) && near(j[4].a_m, 0) && near(j[5].a_m, 0) &&
         near(j[1].d_m, 0) && near(j[2].d_m, 0);
}

}  // namespace

ModelCheck prepare_chain(const RobotModel& model, Chain& chain) {
  const ModelCheck check = validate_robot_model(model);
  if (check.error != ModelError::kNone) return check;
  chain.model = model;
  Scalar reach = 0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointDh& joint = model.joints[i];
    LinkConstants& link = chain.links[i];
    link.a_m = joint.a_m;
    link.d_m = joint.d_m;
    link.cos_alpha = std::cos(joint.alpha_rad);
    link.sin_alpha = std::sin(joint.alpha_rad);
    link.theta_offset_rad = joint.theta_offset_rad;
    reach += std::abs(joint.a_m) + std::abs(joint.d_m);
  }
  if (model.has_tool) reach += model.tool.translation_m.norm();
  chain.reach_m = reach;
  chain.ur_structure = has_ur_structure(model);
  return check;
}

}  // namespace stiffis::kinematics
