#pragma once
// Joint-stiffness identification from a RecordSet (Dumas et al. 2011): finds joint compliances
// x >= 0 (rad/Nm, one value per joint group) and link scales s >= 0 (one per link group,
// link_parameters.h) so that the model deflections A x + L s + (the fixed joints' and links'
// deflection) match the measurements in the least-squares sense. Joints and links outside every
// group keep the values in FixedValues.
//
//  - Only deflection vectors: the problem is linear. Solved as non-negative linear least squares
//    (Lawson-Hanson active set, at most 3 * unknowns outer iterations) on the triangular factor
//    of one Householder QR of the stacked equations (Eigen::HouseholderQR). Non-negativity is a
//    constraint, not a clamp: a joint whose unconstrained value would be negative ends at 0 with
//    the Karush-Kuhn-Tucker conditions met (tests/calibration/fit_synthetic_test.cpp).
//  - Any record with only a magnitude: |A_t x| = |dp| is non-linear. Solved by Eigen's
//    LevenbergMarquardt (unsupported module; MINPACK's lmder) inside an active set for the box
//    0 <= x <= 1e6 x0 (x0 the best single common value): a value that would leave the box is
//    held on the bound it reaches and the rest refitted; a held value whose gradient points
//    into the box is released. A value ending on a bound is reported in at_bound_joint_mask
//    (0 means the data call that joint rigid). Started from 1 + 2 * unknowns deterministic
//    points (x0, and each group x10 and /10); the lowest cost wins.
// Residuals are in SI units, metres for translations and radians for rotations (1 m weighs as
// 1 rad: fine for arms of about 1 m reach). Unknowns are scaled to unit column norm first, so the
// reported condition number does not depend on units.
//
// Before fitting, the problem is checked: a group that changes no measured value, fewer equations
// than unknowns, or a rank-deficient stacked sensitivity (relative singular value below
// FitOptions::rank_tolerance, Eigen::JacobiSVD) is refused, with what is needed in FitResult
// (see describe_fit()). A magnitude fit is also checked at its solution.
//
// Cost: O(equations * unknowns^2) per QR or SVD of the stacked problem; NNLS is one QR plus
// O(unknowns^4) on the triangular factor; LM up to (1 + 2 * unknowns) starts of at most
// FitOptions::max_evaluations evaluations (each O(equations * unknowns^2) for its QR), times the
// bound rounds. Memory: host heap, O(equations * unknowns) doubles for the stacked problem and
// O(records) in FitResult. Re-entrant: no shared state; records and groups are only read.
// Errors: every refusal is a FitStatus; nothing is thrown but std::bad_alloc.

#include <stiffis/calibration/joint_groups.h>
#include <stiffis/calibration/record_set.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace stiffis::calibration {

/// Outcome of fit_joint_stiffness().
enum class FitStatus : std::uint8_t {
  kOk,                 ///< fitted; values and residuals valid
  kInvalidGroups,      ///< group_count outside 1..12 or a joint's or link's group >= group_count
  kNoRecords,          ///< the record set is empty
  kZeroDeflection,     ///< every measured deflection is zero (nothing to identify)
  kJointUnobservable,  ///< some group changes no measured value (unobservable_joint/link_mask)
  kTooFewEquations,    ///< fewer equations than unknowns (more_records_needed)
  kRankDeficient,      ///< enough equations, but some combination is undetermined
  kNotConverged,       ///< LM hit max_evaluations; values are the best found, not a minimum
};

/// Which solver produced the values.
enum class FitMethod : std::uint8_t {
  kNone,                     ///< refused before solving
  kNonNegativeLeastSquares,  ///< every record a vector: linear, global optimum
  kLevenbergMarquardt,       ///< some magnitude-only record: non-linear, local optimum
};

/// Tuning of the fit; the defaults suit measured data in SI units.
struct FitOptions {
  /// Residual evaluations per LM run (Eigen's maxfev), per starting point and bound round.
  int max_evaluations = 400;
  double rank_tolerance = 1e-9;  ///< singular value / largest one below this: not identifiable
};

/// The values of the joints and links that are in no group (kFixed), part of every prediction.
struct FixedValues {
  JointVector joint_compliance_rad_per_nm = JointVector::Zero();  ///< 1/k of fixed joints
  JointVector link_scale = JointVector::Zero();                   ///< s of fixed links (0: rigid)
};

/// A robot model's own values: 1/k per joint, and s = 1 for each link with a compliance.
[[nodiscard]] FixedValues fixed_values_of(const kinematics::RobotModel& robot);

/// Everything the fit found or why it refused.
struct FitResult {
  FitStatus status = FitStatus::kNoRecords;  ///< outcome
  FitMethod method = FitMethod::kNone;       ///< solver used
  int unknowns = 0;                          ///< number of joint groups
  int equations = 0;  ///< scalar equations: 3 per translation, 6 per twist, 1 per magnitude
  int independent_equations = 0;  ///< numerical rank of the (linearised) problem
  int more_records_needed = 0;    ///< kTooFewEquations/kRankDeficient: at least this many more
  /// Bit j: joint j+1's compliance changes no measured value: no record loads it (J_i^T w = 0),
  /// or only translations are measured at a point on its axis (joint 6 at the flange origin).
  std::uint8_t unobservable_joint_mask = 0;
  std::uint8_t undetermined_joint_mask = 0;  ///< bit j: joint j+1 in an undetermined combination
  std::uint8_t at_bound_joint_mask = 0;      ///< bit j: joint j+1's value ended on a bound
  std::uint8_t unobservable_link_mask = 0;   ///< bit i: link i+1's scale changes nothing measured
  std::uint8_t undetermined_link_mask = 0;   ///< bit i: link i+1 in an undetermined combination
  std::uint8_t at_bound_link_mask = 0;       ///< bit i: link i+1's scale ended on a bound
  JointVector compliance_rad_per_nm = JointVector::Zero();  ///< fitted 1/k per joint
  JointVector stiffness_nm_per_rad = JointVector::Zero();   ///< fitted k (inf when 1/k = 0)
  JointVector link_scale = JointVector::Zero();             ///< per link: fitted (or fixed) scale s
  /// Per record: vectors the norm of (predicted - measured) (m, rad); magnitudes the signed
  /// predicted - measured |dp| (m).
  std::vector<double> residual;
  std::vector<double> predicted_magnitude_m;  ///< per record: model |dp|, m
  /// Per joint: standard error of its group's compliance relative to the value,
  /// sqrt(s^2 [(J^T J)^-1]_kk) / x_k with s^2 = sum of squared residuals / (equations - unknowns)
  /// and J the residuals' Jacobian at the solution (to first order also the relative error of k).
  /// Large (> 1) means the data hardly determine that value. NaN when equations == unknowns
  /// (no redundancy to estimate the noise from); inf when the value is 0 or J^T J is singular.
  JointVector relative_standard_error = JointVector::Zero();
  /// Per link: the same for its group's scale; 0 for fixed links and joints (nothing fitted).
  JointVector link_relative_standard_error = JointVector::Zero();
  double rms_residual = 0;      ///< sqrt(sum of squared residuals / equations), m (rad)
  double condition_number = 0;  ///< of the column-scaled (linearised) problem at the solution
  int iterations = 0;           ///< LM iterations of the winning start, all rounds (0 for NNLS)
};

/// Fits one value per group of `groups` to `records`, the joints and links in no group at
/// `fixed`; overwrites `result` entirely. Returns result.status.
FitStatus fit_stiffness(const RecordSet& records, const JointGroups& groups,
                        const FixedValues& fixed, const FitOptions& options, FitResult& result);

/// fit_stiffness() with fixed joints and links rigid (every joint in a group, links fixed: the
/// joint-only fit).
FitStatus fit_joint_stiffness(const RecordSet& records, const JointGroups& groups,
                              const FitOptions& options, FitResult& result);

/// Short English description of a status, e.g. "too few equations for the unknowns".
[[nodiscard]] const char* to_string(FitStatus status);

/// Writes a one-paragraph English explanation of `result` (why it was refused and what would
/// make the fit determined: how many more records, which grouping) into `buffer`, NUL-terminated
/// and truncated to `size`. Returns the length the full text would have (like snprintf).
/// No heap; O(length).
int describe_fit(const FitResult& result, char* buffer, std::size_t size);

}  // namespace stiffis::calibration
