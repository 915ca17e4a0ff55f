#include "calibration/record_set.h"

#include <cmath>

#include "kinematics/forward_kinematics.h"

namespace stiffis::calibration {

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
    case AddStatus::kCapacityExceeded:
      return "more than kMaxRecords (256) records";
    case AddStatus::kNotFinite:
      return "NaN or infinite value";
    case AddStatus::kNegativeMagnitude:
      return "negative deflection magnitude";
  }
  return "unknown status";
}

Matrix6 sensitivity_matrix(const Jacobian& jacobian_base, const Vector6& wrench) {
  Matrix6 a;
  for (int i = 0; i < kJointCount; ++i) {
    const double torque_nm = jacobian_base.col(i).dot(wrench);
    a.col(i) = jacobian_base.col(i) * torque_nm;
  }
  return a;
}

Vector6 predicted_deflection(const Record& record, const JointVector& compliance_rad_per_nm) {
  return record.sensitivity * compliance_rad_per_nm;
}

AddStatus RecordSet::add(const Jacobian& jacobian_base, const Vector6& wrench_n_nm,
                         const Measurement& measured) {
  if (count_ >= kMaxRecords) return AddStatus::kCapacityExceeded;
  if (!jacobian_base.allFinite() || !wrench_n_nm.allFinite() || !measured.deflection.allFinite() ||
      !std::isfinite(measured.magnitude_m)) {
    return AddStatus::kNotFinite;
  }
  if (measured.quantity == MeasuredQuantity::kMagnitude && measured.magnitude_m < 0) {
    return AddStatus::kNegativeMagnitude;
  }
  Record& record = records_[static_cast<std::size_t>(count_)];
  record.sensitivity = sensitivity_matrix(jacobian_base, wrench_n_nm);
  record.measured = measured;
  ++count_;
  return AddStatus::kOk;
}

AddStatus RecordSet::add(const kinematics::Chain& chain, const JointVector& q_rad,
                         const Vector6& wrench_n_nm, const Measurement& measured) {
  if (!q_rad.allFinite()) return AddStatus::kNotFinite;
  return add(kinematics::jacobian_base(chain, q_rad), wrench_n_nm, measured);
}

}  // namespace stiffis::calibration
