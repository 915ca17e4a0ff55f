#include <stiffis/kinematics/robot_model.h>

#include <cmath>
#include <Eigen/LU>

namespace stiffis::kinematics {

static_assert(kMaxLinkLengthM == 10 && kMinJointStiffnessNmPerRad == 1 &&
                  kMaxJointStiffnessNmPerRad == 1e9,
              "to_string(ModelError) states these bounds");

std::string_view RobotModel::name_view() const {
  std::size_t length = 0;
  while (length < name.size() && name[length] != '\0') ++length;
  return {name.data(), length};
}

bool RobotModel::set_name(std::string_view new_name) {
  if (new_name.size() > kMaxRobotNameLength) return false;
  name.fill('\0');
  for (std::size_t i = 0; i < new_name.size(); ++i) name[i] = new_name[i];
  return true;
}

JointVector RobotModel::joint_stiffness() const {
  JointVector k;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    k(static_cast<Eigen::Index>(i)) = joints[i].stiffness_nm_per_rad;
  }
  return k;
}

void RobotModel::set_joint_stiffness(const JointVector& stiffness_nm_per_rad) {
  for (std::size_t i = 0; i < kJointCount; ++i) {
    joints[i].stiffness_nm_per_rad = stiffness_nm_per_rad(static_cast<Eigen::Index>(i));
  }
}

ModelCheck validate_robot_model(const RobotModel& model) {
  if (model.name_view().empty()) return {ModelError::kEmptyName, 0};
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const JointDh& j = model.joints[i];
    const auto joint = static_cast<std::uint8_t>(i + 1);
    const bool finite = std::isfinite(j.a_m) && std::isfinite(j.d_m) &&
                        std::isfinite(j.alpha_rad) && std::isfinite(j.theta_offset_rad) &&
                        std::isfinite(j.min_rad) && std::isfinite(j.max_rad) &&
                        std::isfinite(j.stiffness_nm_per_rad);
    if (!finite) return {ModelError::kNotFinite, joint};
    if (!(j.min_rad < j.max_rad)) return {ModelError::kLimitsInverted, joint};
    if (!(j.stiffness_nm_per_rad >= kMinJointStiffnessNmPerRad &&
          j.stiffness_nm_per_rad <= kMaxJointStiffnessNmPerRad)) {
      return {ModelError::kStiffnessOutOfRange, joint};
    }
    if (std::abs(j.a_m) > kMaxLinkLengthM || std::abs(j.d_m) > kMaxLinkLengthM) {
      return {ModelError::kLengthOutOfRange, joint};
    }
  }
  if (model.has_tool) {
    if (!model.tool.rotation.allFinite() || !model.tool.translation_m.allFinite()) {
      return {ModelError::kNotFinite, 0};
    }
    if (model.tool.translation_m.cwiseAbs().maxCoeff() > kMaxLinkLengthM) {
      return {ModelError::kLengthOutOfRange, 0};
    }
    const Matrix3 should_be_identity = model.tool.rotation.transpose() * model.tool.rotation;
    const Scalar orthonormality_error = (should_be_identity - Matrix3::Identity()).norm();
    // A rotation rebuilt from 17-digit text is orthonormal to ~1e-16; 1e-9 rejects typing errors
    // without rejecting rounded input.
    if (!(orthonormality_error < 1e-9) || !(model.tool.rotation.determinant() > 0)) {
      return {ModelError::kToolNotRigid, 0};
    }
  }
  return {};
}

const char* to_string(ModelError error) {
  switch (error) {
    case ModelError::kNone:
      return "valid";
    case ModelError::kNotFinite:
      return "value is not a finite number";
    case ModelError::kLimitsInverted:
      return "joint limits inverted (min >= max)";
    case ModelError::kStiffnessOutOfRange:
      return "joint stiffness must lie within [1, 1e9] Nm/rad";
    case ModelError::kToolNotRigid:
      return "tool rotation is not a proper rotation matrix";
    case ModelError::kEmptyName:
      return "robot name is empty";
    case ModelError::kLengthOutOfRange:
      return "link length or tool offset above 10 m";
  }
  return "unknown model error";
}

}  // namespace stiffis::kinematics
