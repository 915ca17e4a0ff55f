#include <stiffis/kinematics/robot_model.h>

#include <cmath>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <stiffis/kinematics/precision.h>

namespace stiffis::kinematics {

static_assert(kMaxLinkLengthM == 10 && kMinJointStiffnessNmPerRad == 1 &&
                  kMaxJointStiffnessNmPerRad == Scalar(1e9) && kMinBeamRigidity == 1 &&
                  kMaxBeamRigidity == Scalar(1e15) && kMaxLinkComplianceEntry == Scalar(1e3),
              "to_string(ModelError) states these bounds");

namespace {

bool rigidity_valid(Scalar rigidity) {
  return rigidity == kInfinitelyRigid ||
         (rigidity >= kMinBeamRigidity && rigidity <= kMaxBeamRigidity);
}

ModelError check_link(const JointDh& joint, const LinkCompliance& link) {
  switch (link.kind) {
    case LinkComplianceKind::kRigid:
      return ModelError::kNone;
    case LinkComplianceKind::kBeam: {
      const BeamSection& b = link.beam;
      if (!(b.length_m > 0 && b.length_m <= kMaxLinkLengthM)) {
        return ModelError::kBeamLengthOutOfRange;
      }
      if (!rigidity_valid(b.axial_rigidity_n) || !rigidity_valid(b.torsional_rigidity_nm2) ||
          !rigidity_valid(b.bending_rigidity_1_nm2) || !rigidity_valid(b.bending_rigidity_2_nm2)) {
        return ModelError::kBeamRigidityOutOfRange;
      }
      // The axis is the DH link vector; 1 nm is far below any real link and far above rounding.
      if (std::abs(joint.a_m) + std::abs(joint.d_m) < Scalar(1e-9))
        return ModelError::kBeamAxisUndefined;
      return ModelError::kNone;
    }
    case LinkComplianceKind::kMatrix: {
      const Matrix6& c = link.matrix;
      if (!c.allFinite() || !(c.cwiseAbs().maxCoeff() <= kMaxLinkComplianceEntry)) {
        return ModelError::kLinkComplianceOutOfRange;
      }
      const Scalar size = c.norm();
      if (!((c - c.transpose()).norm() <= precision::kComplianceSymmetry * size)) {
        return ModelError::kLinkComplianceNotSymmetric;
      }
      // Cholesky of C + 1e-12 max|c_ii| I: fixed size (no heap) and no iteration, so the cycle's
      // re-preparation on a load change stays a few times cheaper than with an eigen-solve. It
      // succeeds exactly when no eigenvalue of C is below about -1e-12 of the largest, which
      // leaves a semi-definite matrix rounded to 17 digits accepted.
      const Scalar scale = c.diagonal().cwiseAbs().maxCoeff();
      if (scale == 0) {
        // A PSD matrix with a zero diagonal is zero.
        return c.cwiseAbs().maxCoeff() > 0 ? ModelError::kLinkComplianceNotPositiveSemidefinite
                                           : ModelError::kNone;
      }
      const Eigen::LLT<Matrix6> factor(c + Matrix6::Identity() *
                                               (precision::kCompliancePsdShift * scale));
      if (factor.info() != Eigen::Success) {
        return ModelError::kLinkComplianceNotPositiveSemidefinite;
      }
      return ModelError::kNone;
    }
  }
  return ModelError::kLinkComplianceOutOfRange;
}

}  // namespace

bool is_link_error(ModelError error) {
  switch (error) {
    case ModelError::kBeamLengthOutOfRange:
    case ModelError::kBeamRigidityOutOfRange:
    case ModelError::kBeamAxisUndefined:
    case ModelError::kLinkComplianceOutOfRange:
    case ModelError::kLinkComplianceNotSymmetric:
    case ModelError::kLinkComplianceNotPositiveSemidefinite:
      return true;
    default:
      return false;
  }
}

std::uint8_t RobotModel::compliant_link_mask() const {
  unsigned mask = 0;
  for (std::size_t i = 0; i < kJointCount; ++i) {
    if (links[i].kind != LinkComplianceKind::kRigid) mask |= 1u << i;
  }
  return static_cast<std::uint8_t>(mask);
}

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
  for (std::size_t i = 0; i < kJointCount; ++i) {
    const ModelError link = check_link(model.joints[i], model.links[i]);
    if (link != ModelError::kNone) return {link, static_cast<std::uint8_t>(i + 1)};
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
    if (!(orthonormality_error < precision::kOrthonormality) ||
        !(model.tool.rotation.determinant() > 0)) {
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
    case ModelError::kBeamLengthOutOfRange:
      return "beam length must lie within (0, 10] m";
    case ModelError::kBeamRigidityOutOfRange:
      return "beam rigidity must be 'rigid' or within [1, 1e15] (N, N m^2)";
    case ModelError::kBeamAxisUndefined:
      return "a beam needs a link with a or d non-zero (its axis); give a compliance matrix";
    case ModelError::kLinkComplianceOutOfRange:
      return "link compliance entry not finite or above 1e3 (SI)";
    case ModelError::kLinkComplianceNotSymmetric:
      return "link compliance matrix is not symmetric";
    case ModelError::kLinkComplianceNotPositiveSemidefinite:
      return "link compliance matrix is not positive semi-definite";
  }
  return "unknown model error";
}

}  // namespace stiffis::kinematics
