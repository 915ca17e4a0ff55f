#include <stiffis/calibration/link_parameters.h>
#include <stiffis/calibration/record_set.h>
#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/stiffness/link_compliance.h>

#include <cmath>

namespace stiffis::calibration {

static_assert(kMinDeflectionM == 1e-9 && kMaxDeflectionM == 1 && kMaxRotationRad == 1 &&
                  kMaxLoadN == 1e6,
              "to_string(AddStatus) states these bounds");

int equation_count(MeasuredQuantity quantity) {
  switch (quantity) {
    case MeasuredQuantity::kTranslation:
      return 3;
    case MeasuredQuantity::kTwist:
      return 6;
    case MeasuredQuantity::kMagnitude:
      return 1;
  }
  return 0;
}

const char* to_string(AddStatus status) {
  switch (status) {
    case AddStatus::kOk:
      return "ok";
    case AddStatus::kNotFinite:
      return "NaN or infinite value";
    case AddStatus::kNegativeMagnitude:
      return "negative deflection magnitude";
    case AddStatus::kDeflectionOutOfScale:
      return "deflection out of scale: |dp| must be 0 or within [1e-9, 1] m and a rotation at "
             "most 1 rad (a small elastic deflection; is the unit right?)";
    case AddStatus::kLoadOutOfScale:
      return "load out of scale: |F| and |M| must be at most 1e6 N and 1e6 N m";
  }
  return "unknown status";
}

double magnitude_disagreement(double magnitude_m, const kinematics::Vector3& vector_m) {
  const double norm_m = kinematics::scaled_norm(vector_m);
  const double larger = magnitude_m > norm_m ? magnitude_m : norm_m;
  if (!(larger > 0)) return 0;
  return std::abs(magnitude_m - norm_m) / larger;
}

Matrix6 sensitivity_matrix(const Jacobian& jacobian_base, const Vector6& wrench) {
  Matrix6 a;
  for (Eigen::Index i = 0; i < a.cols(); ++i) {
    const double torque_nm = jacobian_base.col(i).dot(wrench);
    a.col(i) = jacobian_base.col(i) * torque_nm;
  }
  return a;
}

Vector6 predicted_deflection(const Record& record, const JointVector& compliance_rad_per_nm,
                             const JointVector& link_scale) {
  return record.sensitivity * compliance_rad_per_nm + record.link_sensitivity * link_scale;
}

Matrix6 link_sensitivity_matrix(const kinematics::Chain& chain, const JointVector& q_rad,
                                const Vector6& wrench) {
  std::array<kinematics::Pose, kinematics::kJointCount> frames;
  kinematics::link_poses(chain, q_rad, frames);
  const kinematics::Vector3 end = kinematics::forward_kinematics(chain, q_rad).translation_m;
  Matrix6 l;
  for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
    const Matrix6 d =
        stiffness::link_to_end_transform(frames[i].rotation, frames[i].translation_m, end);
    l.col(static_cast<Eigen::Index>(i)) =
        d * (link_pattern(chain.model, i) * (d.transpose() * wrench));
  }
  return l;
}

RecordSet RecordSet::without(int index) const {
  RecordSet fold;
  fold.records_.reserve(records_.size());
  for (std::size_t r = 0; r < records_.size(); ++r) {
    if (static_cast<int>(r) != index) fold.records_.push_back(records_[r]);
  }
  return fold;
}

AddStatus RecordSet::add(const Jacobian& jacobian_base, const Vector6& wrench_n_nm,
                         const Measurement& measured) {
  if (!jacobian_base.allFinite() || !wrench_n_nm.allFinite() || !measured.deflection.allFinite() ||
      !std::isfinite(measured.magnitude_m)) {
    return AddStatus::kNotFinite;
  }
  if (measured.quantity == MeasuredQuantity::kMagnitude && measured.magnitude_m < 0) {
    return AddStatus::kNegativeMagnitude;
  }
  // Scaled norms: a 1e300 or 1e-300 deflection is named as out of scale, not squared into inf/0.
  const double translation_m = measured.quantity == MeasuredQuantity::kMagnitude
                                   ? measured.magnitude_m
                                   : kinematics::scaled_norm(measured.deflection.head<3>());
  const double rotation_rad = measured.quantity == MeasuredQuantity::kTwist
                                  ? kinematics::scaled_norm(measured.deflection.tail<3>())
                                  : 0.0;
  if ((translation_m != 0 && !(translation_m >= kMinDeflectionM)) ||
      translation_m > kMaxDeflectionM || rotation_rad > kMaxRotationRad) {
    return AddStatus::kDeflectionOutOfScale;
  }
  if (kinematics::scaled_norm(wrench_n_nm.head<3>()) > kMaxLoadN ||
      kinematics::scaled_norm(wrench_n_nm.tail<3>()) > kMaxLoadN) {
    return AddStatus::kLoadOutOfScale;
  }
  Record record;
  record.sensitivity = sensitivity_matrix(jacobian_base, wrench_n_nm);
  record.measured = measured;
  records_.push_back(record);
  return AddStatus::kOk;
}

AddStatus RecordSet::add(const kinematics::Chain& chain, const JointVector& q_rad,
                         const Vector6& wrench_n_nm, const Measurement& measured) {
  if (!q_rad.allFinite()) return AddStatus::kNotFinite;
  const AddStatus status = add(kinematics::jacobian_base(chain, q_rad), wrench_n_nm, measured);
  if (status == AddStatus::kOk) {
    records_.back().link_sensitivity = link_sensitivity_matrix(chain, q_rad, wrench_n_nm);
  }
  return status;
}

}  // namespace stiffis::calibration
