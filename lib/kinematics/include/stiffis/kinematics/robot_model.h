#pragma once
// Description of a 6R serial arm in standard (distal) Denavit-Hartenberg parameters:
//   A_i = Rz(theta_i + theta_offset_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i),   0T6 = A_1 ... A_6,
// optionally followed by a constant tool transform (TCP) on the flange. This is the same
// convention as KDL::Frame::DH(a, alpha, d, theta) and Universal Robots' published tables.
//
// A RobotModel is a plain value: fixed-size members, no heap, trivially copyable. Build one from
// a preset (kinematics/ur_presets.h) or a robot file (kinematics/robot_file.h), check it with
// validate_robot_model(), and turn it into a Chain (kinematics/chain.h) for computation.
// Units: metres and radians for the geometry, Nm/rad for joint stiffness.
// Re-entrancy: the functions only read their argument (or write *this); no shared state.
// Errors: a model is refused by value (ModelCheck), never by assertion.

#include <stiffis/kinematics/types.h>

#include <array>
#include <cstdint>
#include <string_view>

namespace stiffis::kinematics {

/// Longest robot name, in characters (without the terminating NUL).
inline constexpr std::size_t kMaxRobotNameLength = 31;

/// One revolute joint and the link after it.
struct JointDh {
  Scalar a_m = 0;                       ///< link length along x_i, metres
  Scalar d_m = 0;                       ///< link offset along z_{i-1}, metres
  Scalar alpha_rad = 0;                 ///< link twist about x_i, radians
  Scalar theta_offset_rad = 0;          ///< added to the joint angle before Rz, radians
  Scalar min_rad = -6.283185307179586;  ///< lowest accepted joint angle (before offset), rad
  Scalar max_rad = 6.283185307179586;   ///< highest accepted joint angle (before offset), rad
  Scalar stiffness_nm_per_rad = 1e5;    ///< joint (gear + link) torsional stiffness, Nm/rad
};

/// A complete arm: six joints plus an optional tool transform on the flange.
struct RobotModel {
  std::array<char, kMaxRobotNameLength + 1> name{};  ///< NUL-terminated, e.g. "ur5e"
  std::array<JointDh, kJointCount> joints{};         ///< joint 1 (base) .. joint 6 (wrist 3)
  bool has_tool = false;                             ///< false: the end frame is the flange
  Pose tool{};                                       ///< flange -> TCP, used when has_tool

  /// The name as a view (up to the first NUL).
  [[nodiscard]] std::string_view name_view() const;
  /// Sets the name; returns false (name unchanged) when longer than kMaxRobotNameLength.
  bool set_name(std::string_view new_name);
  /// Joint stiffnesses as a vector, Nm/rad.
  [[nodiscard]] JointVector joint_stiffness() const;
  /// Sets all six joint stiffnesses, Nm/rad (no validation; see validate_robot_model()).
  void set_joint_stiffness(const JointVector& stiffness_nm_per_rad);
};

/// Physical bounds a model must respect. They keep every product the kernel forms finite and
/// well away from overflow and underflow: a Jacobian entry is at most the reach (6 links and a
/// tool of 10 m each, 70 m), so C = J K^-1 J^T stays below 6 x 70^2 / 1 m/N, and no stiffness
/// ratio exceeds 1e9. The largest industrial arms reach about 4 m; the stiffest gearbox is about
/// 1e7 Nm/rad and a compliant research joint about 10 Nm/rad, so both bounds leave a decade.
inline constexpr Scalar kMaxLinkLengthM = 10;              ///< |a|, |d| and each tool offset, m
inline constexpr Scalar kMinJointStiffnessNmPerRad = 1;    ///< lowest accepted joint stiffness
inline constexpr Scalar kMaxJointStiffnessNmPerRad = 1e9;  ///< highest accepted joint stiffness

/// Why a RobotModel is not usable.
enum class ModelError : std::uint8_t {
  kNone,                 ///< valid
  kNotFinite,            ///< a DH value, limit, stiffness or tool entry is NaN/inf
  kLimitsInverted,       ///< min_rad >= max_rad
  kStiffnessOutOfRange,  ///< stiffness_nm_per_rad outside [kMin.., kMaxJointStiffnessNmPerRad]
  kToolNotRigid,         ///< tool rotation is not orthonormal with det +1 (tolerance 1e-9)
  kEmptyName,            ///< no name
  kLengthOutOfRange,     ///< |a_m|, |d_m| or a tool offset above kMaxLinkLengthM
};

/// Result of validate_robot_model(): the first problem found and the joint it concerns.
struct ModelCheck {
  ModelError error = ModelError::kNone;  ///< kNone when valid
  std::uint8_t joint = 0;                ///< 1..6 for per-joint errors, 0 otherwise
};

/// Checks every field; O(1), no heap.
[[nodiscard]] ModelCheck validate_robot_model(const RobotModel& model);

/// Short English description of an error, e.g. "joint limits inverted (min >= max)".
[[nodiscard]] const char* to_string(ModelError error);

}  // namespace stiffis::kinematics
