#include "sim/trajectory.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <random>
#include <sstream>
#include <Eigen/Dense>

#include "hostio/read_file.h"

namespace stiffis::hostsim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Posture 2's q3 is printed "-+7.5" in the study: the sign is unreadable. +7.5 deg is used
// because the other four postures all have q3 > 0 except posture 1 (-2.26), and +7.5 keeps the
// elbow on the same side as postures 3-5, whose stiffness posture 2's result sits between.
constexpr std::array<StudyPosture, 5> kStudyPostures{{
    {"posture 1", {-4.62, 44.72, -2.26, 40.28, 60.17, 12.15}, 0.055612, 899.0},
    {"posture 2", {1.5, 38.92, 7.5, -30.0, 29.68, -7.49}, 0.044478, 1124.0},
    {"posture 3", {-3.47, 38.67, 12.19, 48.79, 25.62, -5.29}, 0.038791, 1288.0},
    {"posture 4", {-2.42, 45.82, 4.47, -14.39, 54.49, 25.69}, 0.037474, 1334.0},
    {"posture 5", {0.7, 40.52, 5.49, 3.71, 70.41, 5.6}, 0.037475, 1334.2},
}};

bool parse_double(const std::string& text, double& out) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t') ++begin;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(out)) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r') ++end;
  return *end == '\0';
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

}  // namespace

const std::array<StudyPosture, 5>& study_postures() {
  return kStudyPostures;
}

void Trajectory::append(const Trajectory& other) {
  const auto base = static_cast<std::uint16_t>(segment_names.size());
  segment_names.insert(segment_names.end(), other.segment_names.begin(), other.segment_names.end());
  q_rad.insert(q_rad.end(), other.q_rad.begin(), other.q_rad.end());
  for (const auto s : other.segment) segment.push_back(static_cast<std::uint16_t>(base + s));
  if (!process.empty() || !other.process.empty()) {
    process.resize(q_rad.size() - other.q_rad.size());
    if (other.process.empty()) {
      process.resize(q_rad.size());
    } else {
      process.insert(process.end(), other.process.begin(), other.process.end());
    }
  }
}

Trajectory make_study_postures(std::size_t samples_per_posture) {
  Trajectory t;
  for (std::size_t p = 0; p < kStudyPostures.size(); ++p) {
    t.segment_names.emplace_back(kStudyPostures[p].name);
    JointAngles q{};
    for (std::size_t j = 0; j < 6; ++j) q[j] = kStudyPostures[p].q_deg[j] * kDegToRad;
    for (std::size_t i = 0; i < samples_per_posture; ++i) {
      t.q_rad.push_back(q);
      t.segment.push_back(static_cast<std::uint16_t>(p));
    }
  }
  return t;
}

std::array<double, 3> polish_offset_m(const PolishParams& params, double time_s) {
  return {params.half_length_x_m * std::sin(2.0 * std::numbers::pi * time_s / params.period_x_s),
          params.half_width_y_m * std::sin(2.0 * std::numbers::pi * time_s / params.period_y_s),
          0.0};
}

std::optional<Trajectory> make_polish_sweep(const JointAngles& start, std::size_t samples,
                                            double rate_hz, const PolishParams& params,
                                            const KinematicsFn& kinematics, std::string& error) {
  using Vec6 = Eigen::Matrix<double, 6, 1>;
  using Mat6 = Eigen::Matrix<double, 6, 6>;
  using Mat3 = Eigen::Matrix3d;
  const auto to_mat3 = [](const std::array<std::array<double, 3>, 3>& r) {
    Mat3 m;
    for (Eigen::Index i = 0; i < 3; ++i)
      for (Eigen::Index j = 0; j < 3; ++j)
        m(i, j) = r[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    return m;
  };
  const FlangeKinematics home = kinematics(start);
  const Eigen::Vector3d centre =
      Eigen::Vector3d(home.position_m[0], home.position_m[1], home.position_m[2]) +
      Eigen::Vector3d(params.centre_offset_m[0], params.centre_offset_m[1],
                      params.centre_offset_m[2]);
  const Mat3 rotation_goal = to_mat3(home.rotation);

  Trajectory t;
  t.segment_names.emplace_back("polish");
  t.q_rad.reserve(samples);
  Vec6 q = Eigen::Map<const Vec6>(start.data());
  constexpr double kTolerance = 1e-6;  // 1 um and 1 urad: below the wire's 1 urad resolution
  constexpr int kMaxIterations = 100;
  constexpr int kLeadInIterations = 2000;  // start posture -> raster centre (may be far)
  constexpr double kMaxStepRad = 0.05;     // per iteration: keeps the lead-in on one IK branch
  constexpr double kDamping = 1e-3;
  // Pass k = 0 reaches the raster centre from `start`; pass k >= 1 is sample i = k - 1.
  for (std::size_t k = 0; k <= samples; ++k) {
    const std::size_t i = k == 0 ? 0 : k - 1;
    const double time_s = static_cast<double>(i) / rate_hz;
    const std::array<double, 3> offset = polish_offset_m(params, time_s);
    const Eigen::Vector3d goal = centre + Eigen::Vector3d(offset[0], offset[1], offset[2]);
    bool converged = false;
    const int iterations = k == 0 ? kLeadInIterations : kMaxIterations;
    for (int it = 0; it < iterations && !converged; ++it) {
      JointAngles qa{};
      for (std::size_t j = 0; j < 6; ++j) qa[j] = q(static_cast<Eigen::Index>(j));
      const FlangeKinematics now = kinematics(qa);
      const Mat3 r = to_mat3(now.rotation);
      Vec6 e;
      e.head<3>() = goal - Eigen::Vector3d(now.position_m[0], now.position_m[1], now.position_m[2]);
      // Orientation error as half the sum of column cross products: small-angle rotation vector.
      e.tail<3>() =
          0.5 * (r.col(0).cross(rotation_goal.col(0)) + r.col(1).cross(rotation_goal.col(1)) +
                 r.col(2).cross(rotation_goal.col(2)));
      if (e.head<3>().norm() < kTolerance && e.tail<3>().norm() < kTolerance) {
        converged = true;
        break;
      }
      Mat6 jac;
      for (Eigen::Index a = 0; a < 6; ++a)
        for (Eigen::Index b = 0; b < 6; ++b)
          jac(a, b) = now.jacobian[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
      const Mat6 jjt = jac * jac.transpose() + kDamping * kDamping * Mat6::Identity();
      Vec6 step = jac.transpose() * jjt.ldlt().solve(e);
      const double largest = step.cwiseAbs().maxCoeff();
      if (largest > kMaxStepRad) step *= kMaxStepRad / largest;
      q += step;
    }
    if (!converged) {
      char buffer[256];
      std::snprintf(buffer, sizeof buffer,
                    "polishing sweep: inverse kinematics did not converge %s %zu "
                    "(t = %.3f s): the plane is out of reach from the start posture",
                    k == 0 ? "on the way to the raster centre, before sample" : "at sample", i,
                    time_s);
      error = buffer;
      return std::nullopt;
    }
    if (k == 0) continue;
    JointAngles qa{};
    for (std::size_t j = 0; j < 6; ++j) qa[j] = q(static_cast<Eigen::Index>(j));
    t.q_rad.push_back(qa);
    t.segment.push_back(0);
  }
  return t;
}

Trajectory make_joint_sweep(const JointAngles& start, std::size_t samples, double rate_hz) {
  Trajectory t;
  t.segment_names.emplace_back("joint sweep");
  for (std::size_t i = 0; i < samples; ++i) {
    const double phase = 2.0 * std::numbers::pi * static_cast<double>(i) / rate_hz / 2.0;
    JointAngles q = start;
    q[0] += 0.15 * std::sin(phase);
    q[1] += 0.05 * std::sin(phase / 8.0);
    q[2] -= 0.10 * std::sin(phase / 8.0);
    q[3] += 0.05 * std::sin(phase / 8.0);
    q[4] += 0.10 * std::cos(phase);
    t.q_rad.push_back(q);
    t.segment.push_back(0);
  }
  return t;
}

Trajectory make_random(std::size_t samples, double limit_rad, std::uint64_t seed) {
  Trajectory t;
  t.segment_names.emplace_back("random");
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> angle(-limit_rad, limit_rad);
  for (std::size_t i = 0; i < samples; ++i) {
    JointAngles q{};
    for (auto& v : q) v = angle(generator);
    t.q_rad.push_back(q);
    t.segment.push_back(0);
  }
  return t;
}

std::optional<Trajectory> read_csv_trajectory(const std::string& path, std::string& error) {
  std::string text;
  std::string reason;
  if (!hostio::read_file(path, hostio::kTrajectoryFileLimit, text, reason)) {
    error = path + ": cannot open: " + reason;
    return std::nullopt;
  }
  std::istringstream in(std::move(text));
  const auto fail = [&](std::size_t line, const std::string& what) {
    error = path + ":" + std::to_string(line) + ": " + what;
    return std::nullopt;
  };
  constexpr std::array<const char*, 10> kColumns{"q1", "q2",   "q3",   "q4",   "q5",
                                                 "q6", "fx_n", "fy_n", "fz_n", "damping"};
  std::array<int, 10> column_of{};
  column_of.fill(-1);
  bool have_header = false;
  bool have_process = false;
  std::size_t columns = 0;
  Trajectory t;
  t.segment_names.emplace_back(path.substr(path.find_last_of('/') + 1));
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string stripped = trim(line);
    if (stripped.empty() || stripped[0] == '#') continue;
    const auto cells = split_csv(stripped);
    if (!have_header) {
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const std::string name = trim(cells[c]);
        bool known = false;
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
          if (name == kColumns[k]) {
            if (column_of[k] >= 0) return fail(line_number, "column '" + name + "' given twice");
            column_of[k] = static_cast<int>(c);
            known = true;
          }
        }
        if (!known) {
          return fail(line_number,
                      "unknown column '" + name +
                          "' (expected q1..q6 in deg, optional fx_n,fy_n,fz_n,damping)");
        }
      }
      for (std::size_t k = 0; k < 6; ++k) {
        if (column_of[k] < 0)
          return fail(line_number, std::string("missing column ") + kColumns[k]);
      }
      int process_columns = 0;
      for (std::size_t k = 6; k < 10; ++k) process_columns += column_of[k] >= 0 ? 1 : 0;
      if (process_columns != 0 && process_columns != 4) {
        return fail(line_number, "give all of fx_n, fy_n, fz_n, damping or none of them");
      }
      have_process = process_columns == 4;
      columns = cells.size();
      have_header = true;
      continue;
    }
    if (cells.size() != columns) {
      return fail(line_number, "expected " + std::to_string(columns) + " values, found " +
                                   std::to_string(cells.size()));
    }
    std::array<double, 10> v{};
    for (std::size_t k = 0; k < 10; ++k) {
      if (column_of[k] < 0) continue;
      if (!parse_double(cells[static_cast<std::size_t>(column_of[k])], v[k])) {
        return fail(line_number, std::string("column ") + kColumns[k] + ": not a number: '" +
                                     trim(cells[static_cast<std::size_t>(column_of[k])]) + "'");
      }
    }
    JointAngles q{};
    for (std::size_t j = 0; j < 6; ++j) q[j] = v[j] * kDegToRad;
    t.q_rad.push_back(q);
    t.segment.push_back(0);
    if (have_process) {
      ProcessInputs p;
      p.force_n = {v[6], v[7], v[8]};
      p.damping_ratio = v[9];
      t.process.emplace_back(p);
    }
  }
  if (!have_header) return fail(line_number, "empty file: expected a header line q1,...,q6");
  if (t.q_rad.empty()) return fail(line_number, "no samples after the header");
  return t;
}

}  // namespace stiffis::hostsim
