#pragma once
// The Jacobian stiffness kernel: everything the control cycle derives from six joint angles.
//
//   stiffness::Model model;                                   // once, at start-up
//   stiffness::Settings settings;                             // defaults: the study's load
//   if (stiffness::prepare_model(*kinematics::find_ur_preset("ur5e"), settings, model).robot.error
//       != kinematics::ModelError::kNone) { ...refuse to start... }
//   stiffness::Workspace ws;                                  // one per thread/instance
//   stiffness::Output out;
//   ...every cycle:
//   stiffness::Status s = stiffness::compute(model, ws, q_rad, out);
//
// Model (read-only: chain + settings) vs Workspace (per-instance counters and the last frames);
// Output is the caller's and is written only when the input is accepted, so a rejected cycle
// keeps the last good output.
//
// Cost: O(1) per compute(), fixed: one forward pass over the six joints, fixed-size products,
// Eigen's closed-form 3x3 eigenvalues (SelfAdjointEigenSolver::computeDirect); no iteration and
// no data-dependent loop (the CCT adds a fixed O(joints^2) term, each compliant link a fixed
// number of 3x3 products, stiffness/link_compliance.h; a model without link compliance runs
// exactly the joint-only code). Measured cost and sizes:
// docs/performance.md. Memory: Model, Workspace and Output are caller-owned plain values of
// fixed size; no heap, no exceptions, no OS calls. Re-entrancy: compute() only reads the Model
// (share it between threads) and writes its Workspace and Output (one of each per thread).
// Errors: refused input is a Status (the Output keeps the last good values); refused models or
// settings are a ModelStatus from prepare_model(); every output is finite for accepted input.
//
// Units: inputs and matrices SI (rad, m, N, N m; compliance m/N); the scalar indices the rules
// consume are in the study's units: deflection mm, stiffness N/mm.

#include <stiffis/kinematics/ur_singularity.h>
#include <stiffis/stiffness/compliance.h>
#include <stiffis/stiffness/link_compliance.h>

#include <cstdint>

namespace stiffis::stiffness {

/// Kernel options, fixed at prepare_model().
struct Settings {
  /// External wrench at the end frame origin, base frame (fx, fy, fz N, mx, my, mz N m).
  /// Default: the study's 50 N along base -Y at the flange.
  Vector6 working_wrench = (Vector6() << 0, -50, 0, 0, 0, 0).finished();
  /// Surface normal for k_n (base frame; any finite non-zero length: prepare_model normalises it
  /// scaled by its largest component, so neither 1e300 nor 1e-300 overflows). Default base Y, the
  /// study's load axis, so k_n equals k_F with the default load.
  Vector3 surface_normal = Vector3(0, 1, 0);
  kinematics::SingularityThresholds singularity{};  ///< see kinematics/ur_singularity.h
  /// Compute K_X = C^-1 = J^-T K_theta J^-1 (by 3x3 blocks of C reusing K_t) when not
  /// near-singular.
  bool cartesian_stiffness = true;
  /// Use the CCT compliance C = J (K_theta - K_C)^-1 J^T for the working wrench (adds the
  /// Jacobian's derivative and a 6x6 Cholesky, still fixed cost).
  bool complementary_stiffness = false;
};

/// Bounds on the working wrench. 1e6 N is a hundred tonnes, far above any arm's payload, and
/// with the robot bounds (kinematics/robot_model.h) keeps dX = C w below 1e11 m: finite. A force
/// below 1e-6 N (under any force sensor's resolution) is refused rather than taken as none: its
/// |F| / |dp| would be computed from subnormal deflections. Give 0 for no force.
inline constexpr Scalar kMaxWorkingForceN = 1e6;           ///< highest accepted |F|, N
inline constexpr Scalar kMinWorkingForceN = Scalar(1e-6);  ///< lowest accepted |F| other than 0, N
inline constexpr Scalar kMaxWorkingMomentNm = 1e6;         ///< highest accepted |M|, N m

/// Why prepare_model() refused the Settings.
enum class SettingsError : std::uint8_t {
  kNone,
  kNotFinite,          ///< a NaN/inf wrench, normal or threshold
  kZeroNormal,         ///< surface normal is the zero vector
  kNegativeThreshold,  ///< a singularity threshold below 0
  kForceOutOfRange,    ///< |F| not 0 and outside [kMinWorkingForceN, kMaxWorkingForceN]
  kMomentOutOfRange,   ///< |M| above kMaxWorkingMomentNm
};

/// English description of a settings error, with its bound, e.g. "|force| above 1e6 N".
[[nodiscard]] const char* to_string(SettingsError error);

/// Result of prepare_model().
struct ModelStatus {
  kinematics::ModelCheck robot{};  ///< the robot model's first problem (kNone when fine)
  bool settings_valid = true;      ///< false: see settings_error
  SettingsError settings_error = SettingsError::kNone;  ///< the settings' first problem
};

/// The read-only model of one kernel instance.
struct Model {
  kinematics::Chain chain{};  ///< the prepared arm (joint stiffness and limits included)
  Settings settings{};        ///< with surface_normal normalised
  Scalar force_n = 50;        ///< |working force|, N
  Vector3 force_direction = Vector3(0, -1, 0);  ///< working force / |force| (0 if no force)
  LinkCompliances links{};  ///< the robot's link compliances (none: the joint-only kernel)
};

/// Validates `robot` and `settings` and fills `model`; on error `model` is untouched. O(1), no
/// heap; call it at start-up, not in the cycle (it also prepares the chain).
[[nodiscard]] ModelStatus prepare_model(const kinematics::RobotModel& robot,
                                        const Settings& settings, Model& model);

/// Outcome of one compute() call.
enum class Status : std::uint8_t {
  kOk,                   ///< all outputs valid
  kNearSingular,         ///< all outputs finite; flags say which singularity; K_X not computed
  kRejectedNotFinite,    ///< a joint angle is NaN/inf: Output untouched
  kRejectedOutOfLimits,  ///< a joint angle is outside [min_rad, max_rad]: Output untouched
};

/// Bits of Output::flags.
enum OutputFlag : std::uint32_t {
  kFlagNearSingular = 1u << 0,             ///< any singularity flag set (see singularity.flags)
  kFlagCartesianStiffnessValid = 1u << 1,  ///< cartesian_stiffness holds K_X
  kFlagTranslationalSingular = 1u << 2,    ///< C_t numerically singular: K_t zero, max stiffness
                                           ///< and condition capped (kMaxReported...)
  kFlagNoWorkingForce = 1u << 3,           ///< |F| = 0: working/directional stiffness are 0
  kFlagCctApplied = 1u << 4,               ///< compliance is the CCT one
  kFlagCctNotPositiveDefinite = 1u << 5,   ///< K_theta - K_C not PD: conventional C used
};

/// Everything the kernel computes for one posture.
struct Output {
  kinematics::Pose pose{};  ///< end frame (TCP or flange) in the base frame
  kinematics::Jacobian jacobian = Jacobian::Zero();  ///< base frame, ref. point end frame origin
  Matrix6 compliance = Matrix6::Zero();  ///< C (SI), conventional or CCT (flags), + links' D C D^T
  Matrix3 translational_compliance = Matrix3::Zero();  ///< C_t, upper-left block, m/N
  Matrix3 translational_stiffness = Matrix3::Zero();   ///< K_t = C_t^-1, N/m
  Matrix6 cartesian_stiffness = Matrix6::Zero();       ///< K_X, valid only with the flag
  Vector6 deflection = Vector6::Zero();                ///< dX = C w (m, rad)
  Scalar deflection_mm = 0;                            ///< |dp|, translational part of dX, mm
  Scalar working_stiffness_n_per_mm = 0;               ///< |F| / |dp| (the study's Hooke's-law k)
  Scalar force_direction_stiffness_n_per_mm = 0;       ///< k_F = 1 / (u^T C_t u), u = F/|F|
  Scalar normal_stiffness_n_per_mm = 0;                ///< k_n = 1 / (n^T C_t n)
  Scalar min_stiffness_n_per_mm = 0;                   ///< 1 / largest eigenvalue of C_t
  Scalar max_stiffness_n_per_mm = 0;                   ///< 1 / smallest eigenvalue of C_t (capped)
  Vector3 compliance_eigenvalues = Vector3::Zero();    ///< eigenvalues of C_t, ascending, m/N
  Scalar condition_number = 1;                         ///< (1/3) ||C_t||_F ||C_t^-1||_F (capped)
  Scalar manipulability = 0;                           ///< sqrt(det(J_v J_v^T)), m^3
  kinematics::SingularityReport singularity{};         ///< factors, det J, flags
  std::uint32_t flags = 0;                             ///< OutputFlag bits
};

/// Caps used when C_t is numerically singular, so every output stays finite.
inline constexpr Scalar kMaxReportedStiffnessNPerMm = Scalar(1e12);  ///< max stiffness cap
inline constexpr Scalar kMaxReportedConditionNumber = Scalar(1e12);  ///< condition number cap

/// Per-instance state: counters and the frames of the last accepted cycle.
struct Workspace {
  std::uint32_t accepted = 0;                ///< cycles with kOk or kNearSingular
  std::uint32_t near_singular = 0;           ///< cycles with kNearSingular
  std::uint32_t rejected_not_finite = 0;     ///< cycles with kRejectedNotFinite
  std::uint32_t rejected_out_of_limits = 0;  ///< cycles with kRejectedOutOfLimits
  std::uint8_t last_rejected_joint = 0;      ///< 1..6: the joint of the last rejection, 0 none
  kinematics::JointFrames frames{};          ///< axes/origins of the last accepted posture
};

/// One cycle: checks q, then pose, Jacobian, compliance, deflection and indices. See Status.
/// O(1) fixed cost, no heap; writes `ws` always (counters) and `out` only when accepted.
[[nodiscard]] Status compute(const Model& model, Workspace& ws, const JointVector& q_rad,
                             Output& out);

/// Checks q against the model's limits without computing: kOk or a rejection status;
/// `joint` gets the 1-based offending joint (0 when accepted). O(joints), pure.
[[nodiscard]] Status check_joint_angles(const Model& model, const JointVector& q_rad,
                                        std::uint8_t& joint);

/// English name of a status, e.g. "rejected: joint angle out of limits".
[[nodiscard]] const char* to_string(Status status);

}  // namespace stiffis::stiffness
