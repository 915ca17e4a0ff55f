#pragma once
// Description of a 6R serial arm in standard (distal) Denavit-Hartenberg parameters:
//   A_i = Rz(theta_i + theta_offset_i) * Tz(d_i) * Tx(a_i) * Rx(alpha_i),   0T6 = A_1 ... A_6,
// optionally followed by a constant tool transform (TCP) on the flange. This is the same
// convention as KDL::Frame::DH(a, alpha, d, theta) and Universal Robots' published tables.
//
// A RobotModel is a plain value: fixed-size members, no heap, trivially copyable. Build one from
// a preset (kinematics/ur_presets.h) or a robot file (kinematics/robot_file.h), check it with
// validate_robot_model(), and turn it into a Chain (kinematics/chain.h) for computation.
// Units: metres and radians for the geometry, Nm/rad for joint stiffness, SI for link compliance
// (m/N, rad/(N m); rigidities N and N m^2).
// Re-entrancy: the functions only read their argument (or write *this); no shared state.
// Errors: a model is refused by value (ModelCheck), never by assertion.

#include <stiffis/kinematics/types.h>

#include <array>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string_view>

namespace stiffis::kinematics {

/// Longest robot name, in characters (without the terminating NUL).
inline constexpr std::size_t kMaxRobotNameLength = 31;

/// One revolute joint and the link after it.
struct JointDh {
  Scalar a_m = 0;               ///< link length along x_i, metres
  Scalar d_m = 0;               ///< link offset along z_{i-1}, metres
  Scalar alpha_rad = 0;         ///< link twist about x_i, radians
  Scalar theta_offset_rad = 0;  ///< added to the joint angle before Rz, radians
  Scalar min_rad = -2 * std::numbers::pi_v<Scalar>;  ///< lowest accepted angle (before offset), rad
  Scalar max_rad = 2 * std::numbers::pi_v<Scalar>;  ///< highest accepted angle (before offset), rad
  Scalar stiffness_nm_per_rad = 1e5;  ///< joint (gear + link) torsional stiffness, Nm/rad
};

/// A rigidity that stands for "no compliance in this mode" (written `rigid` in a robot file).
inline constexpr Scalar kInfinitelyRigid = std::numeric_limits<Scalar>::infinity();

/// A link as an Euler-Bernoulli cantilever clamped at its proximal end, its tip at the origin of
/// DH frame i. Its axis t points from the origin of frame i-1 to that of frame i, (a, d sin alpha,
/// d cos alpha) in frame i (so a link with a = d = 0 cannot be a beam); bending axis b1 is the
/// part of z_i perpendicular to t (x_i when z_i is along t), b2 = t x b1.
struct BeamSection {
  Scalar length_m = 0;  ///< cantilever length, metres (need not be the DH length)
  Scalar axial_rigidity_n = kInfinitelyRigid;        ///< EA, N (kInfinitelyRigid: none)
  Scalar torsional_rigidity_nm2 = kInfinitelyRigid;  ///< GJ about t, N m^2
  Scalar bending_rigidity_1_nm2 = kInfinitelyRigid;  ///< EI about b1 (tip moves along b2), N m^2
  Scalar bending_rigidity_2_nm2 = kInfinitelyRigid;  ///< EI about b2 (tip moves along b1), N m^2
};

/// How a link's compliance is given.
enum class LinkComplianceKind : std::uint8_t {
  kRigid,   ///< no link compliance (every model before link compliance existed)
  kBeam,    ///< from BeamSection
  kMatrix,  ///< an explicit symmetric positive semi-definite 6x6
};

/// The compliance of link i (between joint i and joint i+1) in the virtual-joint-method form
/// (Pashkevich, Klimchik, Chablat): the twist of frame i's origin, in frame i's axes, per wrench
/// on it, (linear, angular) x (force, moment).
struct LinkCompliance {
  LinkComplianceKind kind = LinkComplianceKind::kRigid;  ///< which member below holds it
  BeamSection beam{};                                    ///< used when kind == kBeam
  Matrix6 matrix = Matrix6::Zero();  ///< used when kind == kMatrix: m/N, m/(N m), rad/(N m)
};

/// A complete arm: six joints plus an optional tool transform on the flange.
struct RobotModel {
  std::array<char, kMaxRobotNameLength + 1> name{};  ///< NUL-terminated, e.g. "ur5e"
  std::array<JointDh, kJointCount> joints{};         ///< joint 1 (base) .. joint 6 (wrist 3)
  bool has_tool = false;                             ///< false: the end frame is the flange
  Pose tool{};                                       ///< flange -> TCP, used when has_tool
  /// links[i]: link i+1, at DH frame i+1; all kRigid by default (joint compliance only).
  std::array<LinkCompliance, kJointCount> links{};

  /// The name as a view (up to the first NUL).
  [[nodiscard]] std::string_view name_view() const;
  /// Sets the name; returns false (name unchanged) when longer than kMaxRobotNameLength.
  bool set_name(std::string_view new_name);
  /// Joint stiffnesses as a vector, Nm/rad.
  [[nodiscard]] JointVector joint_stiffness() const;
  /// Sets all six joint stiffnesses, Nm/rad (no validation; see validate_robot_model()).
  void set_joint_stiffness(const JointVector& stiffness_nm_per_rad);
  /// Bit i set when link i+1 is not rigid.
  [[nodiscard]] std::uint8_t compliant_link_mask() const;
};

/// Physical bounds a model must respect. They keep every product the kernel forms finite and
/// well away from overflow and underflow: a Jacobian entry is at most the reach (6 links and a
/// tool of 10 m each, 70 m), so C = J K^-1 J^T stays below 6 x 70^2 / 1 m/N, and no stiffness
/// ratio exceeds 1e9. The largest industrial arms reach about 4 m; the stiffest gearbox is about
/// 1e7 Nm/rad and a compliant research joint about 10 Nm/rad, so both bounds leave a decade.
inline constexpr Scalar kMaxLinkLengthM = 10;              ///< |a|, |d| and each tool offset, m
inline constexpr Scalar kMinJointStiffnessNmPerRad = 1;    ///< lowest accepted joint stiffness
inline constexpr Scalar kMaxJointStiffnessNmPerRad = 1e9;  ///< highest accepted joint stiffness
/// A beam rigidity (EA in N; GJ, EI in N m^2) is kInfinitelyRigid or within these bounds: a 10 m
/// beam of rigidity 1 gives a compliance of 333 m/N, the explicit matrix's bound; a solid steel bar
/// of 0.3 m diameter has EI = 8e7 N m^2 and EA = 1.4e10 N, so 1e15 leaves decades.
inline constexpr Scalar kMinBeamRigidity = 1;  ///< lowest accepted EA, GJ or EI (SI)
inline constexpr Scalar kMaxBeamRigidity =
    Scalar(1e15);  ///< highest accepted finite EA, GJ or EI (SI)
/// Largest |entry| of an explicit link compliance (SI), the beam bound above.
inline constexpr Scalar kMaxLinkComplianceEntry = 1e3;

/// Why a RobotModel is not usable.
enum class ModelError : std::uint8_t {
  kNone,                      ///< valid
  kNotFinite,                 ///< a DH value, limit, stiffness or tool entry is NaN/inf
  kLimitsInverted,            ///< min_rad >= max_rad
  kStiffnessOutOfRange,       ///< stiffness_nm_per_rad outside [kMin.., kMaxJointStiffnessNmPerRad]
  kToolNotRigid,              ///< tool rotation is not orthonormal with det +1 (tolerance 1e-9)
  kEmptyName,                 ///< no name
  kLengthOutOfRange,          ///< |a_m|, |d_m| or a tool offset above kMaxLinkLengthM
  kBeamLengthOutOfRange,      ///< a beam length not within (0, kMaxLinkLengthM]
  kBeamRigidityOutOfRange,    ///< a beam rigidity neither kInfinitelyRigid nor in [kMin..,
                              ///< kMaxBeamRigidity]
  kBeamAxisUndefined,         ///< a beam on a link with a = d = 0 (no direction; give a matrix)
  kLinkComplianceOutOfRange,  ///< an explicit entry NaN/inf or above the entry bound
  kLinkComplianceNotSymmetric,             ///< |C - C^T| > 1e-9 |C| (Frobenius)
  kLinkComplianceNotPositiveSemidefinite,  ///< C + 1e-12 max|c_ii| I has no Cholesky factor
};

/// True for the errors of ModelCheck::joint's link (kBeam... and kLinkCompliance...).
[[nodiscard]] bool is_link_error(ModelError error);

/// Result of validate_robot_model(): the first problem found and the joint it concerns.
struct ModelCheck {
  ModelError error = ModelError::kNone;  ///< kNone when valid
  std::uint8_t joint = 0;  ///< 1..6 for per-joint (and, is_link_error, per-link) errors, else 0
};

/// Checks every field; O(1) (a fixed-size 6x6 Cholesky per explicit link matrix), no heap.
[[nodiscard]] ModelCheck validate_robot_model(const RobotModel& model);

/// Short English description of an error, e.g. "joint limits inverted (min >= max)".
[[nodiscard]] const char* to_string(ModelError error);

}  // namespace stiffis::kinematics
