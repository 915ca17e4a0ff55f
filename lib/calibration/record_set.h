#pragma once
// Measurement records for joint-stiffness identification (Dumas, Caro, Garnier, Furet 2011,
// "Joint stiffness identification of six-revolute industrial serial robots").
//
// Model: with joint compliances x = (1/k_1 .. 1/k_6) (rad/Nm), the Cartesian deflection of the
// loaded point under an external wrench w is dX = J K^-1 J^T w = A(q, w) x, where column i of
// the 6x6 sensitivity A is J_i (J_i^T w): the twist of joint i times the torque w puts on it.
// The Jacobian must be the base-frame geometric Jacobian whose reference point is where the load
// acts and the deflection is measured (flange or TCP origin); w = (fx, fy, fz, mx, my, mz) in
// the base frame, N and Nm, moments about that point. Deflections are (dx, dy, dz) in metres and
// (rx, ry, rz) small rotations in radians, base frame.
//
// A RecordSet is the Model of the calibration (read by fit_joint_stiffness()): fixed capacity
// kMaxRecords, no heap, ~100 KB; not thread-safe while being filled, read-only afterwards.

#include <array>
#include <cstdint>

#include "calibration/capacity.h"
#include "kinematics/chain.h"
#include "kinematics/types.h"

namespace stiffis::calibration {

using kinematics::Jacobian;
using kinematics::JointVector;
using kinematics::Matrix6;
using kinematics::Vector6;

/// What was measured for a record.
enum class MeasuredQuantity : std::uint8_t {
  kTranslation,  ///< the deflection vector (dx, dy, dz): three equations
  kTwist,        ///< translation and small rotation (dx, dy, dz, rx, ry, rz): six equations
  kMagnitude,    ///< only |(dx, dy, dz)|: one (non-linear) equation
};

/// One measured deflection.
struct Measurement {
  MeasuredQuantity quantity = MeasuredQuantity::kMagnitude;  ///< which fields below are used
  Vector6 deflection = Vector6::Zero();  ///< (m, m, m, rad, rad, rad), base frame
  double magnitude_m = 0;                ///< |translation|, m (kMagnitude only)
};

/// Number of scalar equations a measurement contributes (3, 6 or 1).
[[nodiscard]] int equation_count(MeasuredQuantity quantity);

/// One record: the posture's sensitivity and what was measured there.
struct Record {
  /// Column i: deflection (m, rad) per unit compliance (rad/Nm) of joint i, = J_i (J_i^T w).
  Matrix6 sensitivity = Matrix6::Zero();
  Measurement measured{};  ///< the measured deflection
};

/// Why a record was refused.
enum class AddStatus : std::uint8_t {
  kOk,                 ///< stored
  kCapacityExceeded,   ///< already kMaxRecords records
  kNotFinite,          ///< NaN/inf in the Jacobian, wrench or measurement
  kNegativeMagnitude,  ///< a measured magnitude below zero
};

/// Short English description of a status, e.g. "more than kMaxRecords (256) records".
[[nodiscard]] const char* to_string(AddStatus status);

/// The sensitivity A(q, w) from a base-frame Jacobian and the wrench: column i = J_i (J_i^T w).
[[nodiscard]] Matrix6 sensitivity_matrix(const Jacobian& jacobian_base, const Vector6& wrench);

/// Deflection predicted by the model for joint compliances `compliance_rad_per_nm`: A x.
[[nodiscard]] Vector6 predicted_deflection(const Record& record,
                                           const JointVector& compliance_rad_per_nm);

/// The measurements of one calibration problem (fixed capacity, no heap).
class RecordSet {
 public:
  /// Adds a record from a base-frame Jacobian at the loaded point. O(1).
  AddStatus add(const Jacobian& jacobian_base, const Vector6& wrench_n_nm,
                const Measurement& measured);
  /// Adds a record from a posture: computes the Jacobian of `chain` at `q_rad` (end frame:
  /// flange, or TCP when the model has a tool). O(1).
  AddStatus add(const kinematics::Chain& chain, const JointVector& q_rad,
                const Vector6& wrench_n_nm, const Measurement& measured);
  /// Number of stored records.
  [[nodiscard]] int size() const { return count_; }
  /// Record `index` (0-based, < size()).
  [[nodiscard]] const Record& operator[](int index) const {
    return records_[static_cast<std::size_t>(index)];
  }
  /// Removes every record.
  void clear() { count_ = 0; }

 private:
  std::array<Record, kMaxRecords> records_{};
  int count_ = 0;
};

}  // namespace stiffis::calibration
