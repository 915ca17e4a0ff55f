#include <stiffis/stiffness/kernel.h>

#include <cmath>

#include "symmetric_eigen3.h"

namespace stiffis::stiffness {
namespace {

constexpr Scalar kMetresPerMm = Scalar(1e-3);
static_assert(kMinWorkingForceN == Scalar(1e-6) && kMaxWorkingForceN == Scalar(1e6) &&
                  kMaxWorkingMomentNm == Scalar(1e6),
              "to_string(SettingsError) states these bounds");

SettingsError check_settings(const Settings& s) {
  const auto& t = s.singularity;
  if (!s.working_wrench.allFinite() || !s.surface_normal.allFinite() ||
      !std::isfinite(t.elbow_sin) || !std::isfinite(t.wrist_sin) ||
      !std::isfinite(t.shoulder_radius_m) || !std::isfinite(t.normalized_determinant)) {
    return SettingsError::kNotFinite;
  }
  if (s.surface_normal.cwiseAbs().maxCoeff() == 0) return SettingsError::kZeroNormal;
  if (t.elbow_sin < 0 || t.wrist_sin < 0 || t.shoulder_radius_m < 0 ||
      t.normalized_determinant < 0) {
    return SettingsError::kNegativeThreshold;
  }
  // Scaled by the largest component first: 1e300 neither overflows nor 1e-300 underflows to a
  // "no force".
  const Scalar force_n = kinematics::scaled_norm(s.working_wrench.head<3>());
  if (force_n != 0 && !(force_n >= kMinWorkingForceN && force_n <= kMaxWorkingForceN)) {
    return SettingsError::kForceOutOfRange;
  }
  if (!(kinematics::scaled_norm(s.working_wrench.tail<3>()) <= kMaxWorkingMomentNm)) {
    return SettingsError::kMomentOutOfRange;
  }
  return SettingsError::kNone;
}

// 1/x in N/mm for a compliance x in m/N, capped so that a (numerically) zero compliance still
// yields a finite, flagged figure.
Scalar stiffness_n_per_mm(Scalar compliance_m_per_n) {
  const Scalar floor = kMetresPerMm / kMaxReportedStiffnessNPerMm;
  return compliance_m_per_n > floor ? kMetresPerMm / compliance_m_per_n
                                    : kMaxReportedStiffnessNPerMm;
}

}  // namespace

ModelStatus prepare_model(const kinematics::RobotModel& robot, const Settings& settings,
                          Model& model) {
  ModelStatus status;
  kinematics::Chain chain;
  status.robot = kinematics::prepare_chain(robot, chain);
  status.settings_error = check_settings(settings);
  status.settings_valid = status.settings_error == SettingsError::kNone;
  if (status.robot.error != kinematics::ModelError::kNone || !status.settings_valid) return status;
  model.chain = chain;
  model.settings = settings;
  const Vector3& normal = settings.surface_normal;
  model.settings.surface_normal = normal / normal.cwiseAbs().maxCoeff();  // now |n| in [1, 2]
  model.settings.surface_normal.normalize();
  const Vector3 force = settings.working_wrench.head<3>();
  model.force_n = kinematics::scaled_norm(force);
  model.force_direction = model.force_n > 0 ? Vector3(force / model.force_n) : Vector3::Zero();
  prepare_link_compliances(robot, model.links);
  return status;
}

Status check_joint_angles(const Model& model, const JointVector& q_rad, std::uint8_t& joint) {
  joint = 0;
  for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
    const Scalar q = q_rad(static_cast<Eigen::Index>(i));
    if (!std::isfinite(q)) {
      joint = static_cast<std::uint8_t>(i + 1);
      return Status::kRejectedNotFinite;
    }
  }
  for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
    const Scalar q = q_rad(static_cast<Eigen::Index>(i));
    const kinematics::JointDh& limits = model.chain.model.joints[i];
    if (q < limits.min_rad || q > limits.max_rad) {
      joint = static_cast<std::uint8_t>(i + 1);
      return Status::kRejectedOutOfLimits;
    }
  }
  return Status::kOk;
}

Status compute(const Model& model, Workspace& ws, const JointVector& q_rad, Output& out) {
  std::uint8_t bad_joint = 0;
  const Status input = check_joint_angles(model, q_rad, bad_joint);
  if (input != Status::kOk) {
    ws.last_rejected_joint = bad_joint;
    if (input == Status::kRejectedNotFinite)
      ++ws.rejected_not_finite;
    else
      ++ws.rejected_out_of_limits;
    return input;
  }
  const Settings& settings = model.settings;
  const kinematics::Chain& chain = model.chain;
  const JointVector joint_stiffness = chain.model.joint_stiffness();
  std::uint32_t flags = 0;

  kinematics::pose_and_jacobian(chain, q_rad, ws.frames, out.jacobian);
  const Jacobian& jacobian = out.jacobian;
  out.pose = ws.frames.end;
  out.singularity =
      kinematics::singularity_report(chain, ws.frames, jacobian, settings.singularity);
  const bool near_singular = out.singularity.flags != 0;
  if (near_singular) flags |= kFlagNearSingular;

  out.compliance = cartesian_compliance(jacobian, joint_stiffness);
  if (settings.complementary_stiffness) {
    std::array<Jacobian, kinematics::kJointCount> derivative;
    kinematics::jacobian_derivative(ws.frames, derivative);
    const Matrix6 complementary = complementary_stiffness(derivative, settings.working_wrench);
    if (cct_compliance(jacobian, joint_stiffness, complementary, out.compliance)) {
      flags |= kFlagCctApplied;
    } else {
      flags |= kFlagCctNotPositiveDefinite;
    }
  }
  // Links add to either compliance; the CCT's geometric stiffness covers the joints only.
  if (model.links.compliant_mask != 0) {
    add_link_compliance(chain, ws.frames, model.links, out.compliance);
  }

  const Matrix6& compliance = out.compliance;
  out.translational_compliance = compliance.topLeftCorner<3, 3>();
  const Matrix3& ct = out.translational_compliance;
  out.deflection.noalias() = compliance * settings.working_wrench;
  const Scalar deflection_m = out.deflection.head<3>().norm();
  out.deflection_mm = deflection_m / kMetresPerMm;

  if (model.force_n > 0) {
    out.working_stiffness_n_per_mm = stiffness_n_per_mm(deflection_m / model.force_n);
    out.force_direction_stiffness_n_per_mm =
        stiffness_n_per_mm(model.force_direction.dot(ct * model.force_direction));
  } else {
    flags |= kFlagNoWorkingForce;
    out.working_stiffness_n_per_mm = 0;
    out.force_direction_stiffness_n_per_mm = 0;
  }
  out.normal_stiffness_n_per_mm =
      stiffness_n_per_mm(settings.surface_normal.dot(ct * settings.surface_normal));

  out.compliance_eigenvalues = symmetric_eigenvalues3(ct);
  out.min_stiffness_n_per_mm = stiffness_n_per_mm(out.compliance_eigenvalues(2));
  out.max_stiffness_n_per_mm = stiffness_n_per_mm(out.compliance_eigenvalues(0));

  Matrix3 ct_inverse;
  if (invert_symmetric3(ct, ct_inverse)) {
    out.translational_stiffness = ct_inverse;
    // K_X = C^-1 only away from singularities: there it grows as 1/det J and is meaningless.
    // Inverting C by blocks reuses K_t; C = J K^-1 J^T is invertible exactly when J is.
    if (settings.cartesian_stiffness && !near_singular &&
        invert_compliance6(compliance, ct_inverse, out.cartesian_stiffness)) {
      flags |= kFlagCartesianStiffnessValid;
    }
    const Scalar condition = frobenius_condition3(ct, ct_inverse);
    out.condition_number =
        condition < kMaxReportedConditionNumber ? condition : kMaxReportedConditionNumber;
  } else {
    flags |= kFlagTranslationalSingular;
    out.translational_stiffness.setZero();
    out.condition_number = kMaxReportedConditionNumber;
  }
  if (!(flags & kFlagCartesianStiffnessValid)) out.cartesian_stiffness.setZero();  // no stale K_X
  out.manipulability = translational_manipulability(jacobian);
  out.flags = flags;

  ++ws.accepted;
  ws.last_rejected_joint = 0;
  if (near_singular) {
    ++ws.near_singular;
    return Status::kNearSingular;
  }
  return Status::kOk;
}

const char* to_string(SettingsError error) {
  switch (error) {
    case SettingsError::kNone:
      return "valid";
    case SettingsError::kNotFinite:
      return "a force, normal or threshold is not a finite number";
    case SettingsError::kZeroNormal:
      return "the surface normal is zero";
    case SettingsError::kNegativeThreshold:
      return "a singularity threshold is negative";
    case SettingsError::kForceOutOfRange:
      return "|force| must be 0 or within [1e-6, 1e6] N";
    case SettingsError::kMomentOutOfRange:
      return "|moment| above 1e6 N m";
  }
  return "unknown settings error";
}

const char* to_string(Status status) {
  switch (status) {
    case Status::kOk:
      return "ok";
    case Status::kNearSingular:
      return "near a singularity (outputs finite, flagged)";
    case Status::kRejectedNotFinite:
      return "rejected: joint angle is NaN or infinite";
    case Status::kRejectedOutOfLimits:
      return "rejected: joint angle out of limits";
  }
  return "unknown status";
}

}  // namespace stiffis::stiffness
