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
// Links (virtual-joint method, stiffness/link_compliance.h): link i's compliance s_i P_i (see
// link_parameters.h) adds D_i s_i P_i D_i^T w, linear in s_i too: dX = A x + L s, L's column i
// being D_i P_i D_i^T w.
//
// A RecordSet is the Model of the calibration (read by fit_joint_stiffness()). Host code: the
// records live in a std::vector (no cap; add() may allocate, reserve() first to avoid repeated
// growth). Not thread-safe while being filled; concurrent const use (fits) is safe afterwards.
// Errors are returned as AddStatus, never thrown by this code (std::bad_alloc from the vector
// is the only exception that can leave add()).

#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/types.h>

#include <cstddef>
#include <cstdint>
#include <vector>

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
  /// Column i: deflection (m, rad) per unit scale of link i's pattern, D_i P_i D_i^T w; zero for
  /// records added from a Jacobian alone.
  Matrix6 link_sensitivity = Matrix6::Zero();
  Measurement measured{};  ///< the measured deflection
};

/// The scale a measurement must have. A linear compliance model holds for small deflections:
/// beyond 1 m or 1 rad the arm is not deflecting, it is moving (or the unit is wrong). Below 1 nm
/// no gauge resolves a deflection, and the fit's products approach underflow. 0 (rigid) is
/// accepted. Loads above 1e6 N or N m (a hundred tonnes) are as far from any calibration rig.
inline constexpr double kMinDeflectionM = 1e-9;  ///< smallest |dp| other than 0, m
inline constexpr double kMaxDeflectionM = 1;     ///< largest |dp|, m
inline constexpr double kMaxRotationRad = 1;     ///< largest |(rx, ry, rz)|, rad
inline constexpr double kMaxLoadN = 1e6;         ///< largest |F| (N) and |M| (N m)

/// Relative tolerance between a record's |dp| column and the norm of its (dx, dy, dz): 5 %, ten
/// times the rounding of a magnitude printed to 3 digits and five times a dial gauge's 1 %
/// error, far below a column that contradicts the vector.
inline constexpr double kMagnitudeTolerance = 0.05;

/// |magnitude - |vector|| / max(magnitude, |vector|): 0 when they agree, 1 (100 %) when one is 0
/// and the other not, 0 when both are 0. Norm scaled first: no overflow or underflow.
[[nodiscard]] double magnitude_disagreement(double magnitude_m,
                                            const kinematics::Vector3& vector_m);

/// Why a record was refused.
enum class AddStatus : std::uint8_t {
  kOk,                    ///< stored
  kNotFinite,             ///< NaN/inf in the Jacobian, wrench or measurement
  kNegativeMagnitude,     ///< a measured magnitude below zero
  kDeflectionOutOfScale,  ///< |dp| not 0 and outside [kMinDeflectionM, kMaxDeflectionM], or a
                          ///< rotation above kMaxRotationRad
  kLoadOutOfScale,        ///< |F| or |M| above kMaxLoadN
};

/// Short English description of a status, e.g. "NaN or infinite value".
[[nodiscard]] const char* to_string(AddStatus status);

/// The sensitivity A(q, w) from a base-frame Jacobian and the wrench: column i = J_i (J_i^T w).
/// O(36), no heap.
[[nodiscard]] Matrix6 sensitivity_matrix(const Jacobian& jacobian_base, const Vector6& wrench);

/// Deflection predicted for joint compliances `compliance_rad_per_nm` and link scales
/// `link_scale`: A x + L s (m, rad).
[[nodiscard]] Vector6 predicted_deflection(const Record& record,
                                           const JointVector& compliance_rad_per_nm,
                                           const JointVector& link_scale = JointVector::Zero());

/// L(q, w) of `chain` at `q_rad` for wrench `wrench` at the end frame origin: column i =
/// D_i P_i D_i^T w (link_parameters.h). O(36) per link, no heap.
[[nodiscard]] Matrix6 link_sensitivity_matrix(const kinematics::Chain& chain,
                                              const JointVector& q_rad, const Vector6& wrench);

/// The measurements of one calibration problem, in the order added.
class RecordSet {
 public:
  /// Adds a record from a base-frame Jacobian at the loaded point. Amortised O(1); a refused
  /// record leaves the set unchanged.
  AddStatus add(const Jacobian& jacobian_base, const Vector6& wrench_n_nm,
                const Measurement& measured);
  /// Adds a record from a posture: computes the Jacobian of `chain` at `q_rad` (end frame:
  /// flange, or TCP when the model has a tool) and the link sensitivities. Amortised O(1).
  AddStatus add(const kinematics::Chain& chain, const JointVector& q_rad,
                const Vector6& wrench_n_nm, const Measurement& measured);
  /// Number of stored records.
  [[nodiscard]] int size() const { return static_cast<int>(records_.size()); }
  /// Record `index` (0-based, < size(); not checked).
  [[nodiscard]] const Record& operator[](int index) const {
    return records_[static_cast<std::size_t>(index)];
  }
  /// Makes room for `count` records, so that adding up to that many does not reallocate.
  void reserve(std::size_t count) { records_.reserve(count); }
  /// Removes every record (keeps the storage).
  void clear() { records_.clear(); }
  /// A copy of the set without record `index` (0-based, < size(); not checked): a leave-one-out
  /// fold. O(records).
  [[nodiscard]] RecordSet without(int index) const;

 private:
  std::vector<Record> records_;
};

}  // namespace stiffis::calibration
