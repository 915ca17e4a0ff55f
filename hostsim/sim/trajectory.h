#pragma once
// Joint trajectories the simulator plays: the study's five postures in turn, a polishing raster
// over a horizontal plane, uniform random postures, or a CSV file. A trajectory is generated in
// full before the run starts (host side, heap allowed), so the send loop only indexes arrays.

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace stiffis::hostsim {

using JointAngles = std::array<double, 6>;  ///< q1..q6 in rad

/// One posture of the source study (Table of FE results), angles in degrees as printed.
struct StudyPosture {
  const char* name;             ///< "posture 1" .. "posture 5"
  std::array<double, 6> q_deg;  ///< joint angles, deg (posture 2: q3 = +7.5, see .cpp)
  double deformation_mm;        ///< the study's FE deformation under 50 N, mm
  double stiffness_n_per_mm;    ///< the study's FE stiffness, N/mm
};

/// The five postures of the source study, in the study's order.
const std::array<StudyPosture, 5>& study_postures();

/// Optional per-sample process inputs (latched on the bus; sent when they change).
struct ProcessInputs {
  std::array<double, 3> force_n{0.0, -50.0, 0.0};  ///< working load at the flange, base frame, N
  double damping_ratio = 0.05;                     ///< process damping ratio (dimensionless)
};

/// A trajectory: one joint sample per send period, each tagged with the segment it belongs to
/// (a posture, "polish", "random" or the CSV file) for per-segment tables.
struct Trajectory {
  std::vector<JointAngles> q_rad;                     ///< joint angles per sample, rad
  std::vector<std::uint16_t> segment;                 ///< index into segment_names, per sample
  std::vector<std::string> segment_names;             ///< human-readable segment labels
  std::vector<std::optional<ProcessInputs>> process;  ///< per sample (CSV only), else empty

  [[nodiscard]] std::size_t size() const { return q_rad.size(); }
  /// Append all samples of `other` (segment indices are re-based).
  void append(const Trajectory& other);
};

/// The study's five postures in turn, each held for `samples_per_posture` samples.
Trajectory make_study_postures(std::size_t samples_per_posture);

/// Flange pose and geometric Jacobian, as the polishing sweep's inverse kinematics needs them.
struct FlangeKinematics {
  std::array<double, 3> position_m{};               ///< flange origin in the base frame, m
  std::array<std::array<double, 3>, 3> rotation{};  ///< base-frame rotation, row-major
  std::array<std::array<double, 6>, 6> jacobian{};  ///< [v; w] = J qdot, base frame, row-major
};
/// Forward kinematics callback (the robot model's; the simulator passes lib/kinematics).
using KinematicsFn = std::function<FlangeKinematics(const JointAngles&)>;

/// Polishing raster on a horizontal plane: the flange keeps the orientation it has at `start`
/// and the height of its position there, moved by `centre_offset_m`; its position follows
/// x = x0 + a sin(2 pi t / period_x), y = y0 + b sin(2 pi t / period_y) (a smooth sinusoidal
/// raster: fast strokes along x, a slow sweep along y). Joint angles come from damped-least-
/// squares inverse kinematics (first from `start` to the raster centre, then each sample from
/// the previous one), so the joint trajectory is as smooth as the path. Returns nullopt (and
/// sets `error`) if the IK does not converge to 1 um / 1 urad at some sample (plane out of reach).
struct PolishParams {
  /// From the start posture's flange to the raster centre, base frame, m. The study's postures
  /// all reach out along base -x with the elbow nearly straight (q3 ~ 0, close to the elbow
  /// singularity): the default pulls the plane 0.15 m toward the base so the strokes stay well
  /// inside the workspace.
  std::array<double, 3> centre_offset_m{0.15, 0.0, 0.0};
  double half_length_x_m = 0.10;  ///< stroke amplitude along base x, m
  double half_width_y_m = 0.05;   ///< sweep amplitude along base y, m
  double period_x_s = 2.0;        ///< one back-and-forth stroke, s
  double period_y_s = 16.0;       ///< one full sweep across the plane and back, s
};
/// The raster's offset from its centre at `time_s` (base frame, m; z is 0): what the sweep
/// follows, and what `stiffis plan --raster polish` plans.
std::array<double, 3> polish_offset_m(const PolishParams& params, double time_s);
std::optional<Trajectory> make_polish_sweep(const JointAngles& start, std::size_t samples,
                                            double rate_hz, const PolishParams& params,
                                            const KinematicsFn& kinematics, std::string& error);

/// A joint-space polishing sweep that needs no kinematics: q1 and q5 swing sinusoidally, q2/q3/q4
/// move in counter-phase about `start` (the fallback when no robot model is available).
Trajectory make_joint_sweep(const JointAngles& start, std::size_t samples, double rate_hz);

/// Uniform random postures: each joint independently in [-limit_rad, +limit_rad], from `seed`.
Trajectory make_random(std::size_t samples, double limit_rad, std::uint64_t seed);

/// Reads a CSV trajectory. Header names the columns: q1..q6 (deg) required; fx_n, fy_n, fz_n,
/// damping optional (all four or none). '#' starts a comment line. Returns nullopt and sets
/// `error` to "FILE:LINE: message" on any bad line.
std::optional<Trajectory> read_csv_trajectory(const std::string& path, std::string& error);

}  // namespace stiffis::hostsim
