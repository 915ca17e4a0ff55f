#include "tool_path.h"

#include <cmath>
#include <numbers>
#include <optional>
#include <Eigen/Geometry>

#include "args.h"
#include "csv.h"
#include "sim/trajectory.h"

namespace stiffis::cli {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kQuaternionTolerance = 1e-6;

}  // namespace

kinematics::Matrix3 rotation_from_rpy_deg(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw * kDegToRad, kinematics::Vector3::UnitZ()) *
          Eigen::AngleAxisd(pitch * kDegToRad, kinematics::Vector3::UnitY()) *
          Eigen::AngleAxisd(roll * kDegToRad, kinematics::Vector3::UnitX()))
      .toRotationMatrix();
}

ToolPath read_tool_path_csv(std::istream& in, const std::string& source) {
  CsvReader csv(in, source);
  const char* const position_names[] = {"x_mm", "y_mm", "z_mm"};
  const char* const quaternion_names[] = {"qw", "qx", "qy", "qz"};
  const char* const rpy_names[] = {"roll_deg", "pitch_deg", "yaw_deg"};
  std::size_t position[3];
  for (int k = 0; k < 3; ++k) position[k] = csv.require_column(position_names[k]);
  std::optional<std::size_t> quaternion[4];
  std::optional<std::size_t> rpy[3];
  int quaternion_found = 0;
  int rpy_found = 0;
  for (int k = 0; k < 4; ++k)
    quaternion_found += (quaternion[k] = csv.find_column(quaternion_names[k])) ? 1 : 0;
  for (int k = 0; k < 3; ++k) rpy_found += (rpy[k] = csv.find_column(rpy_names[k])) ? 1 : 0;
  const bool use_quaternion = quaternion_found == 4 && rpy_found == 0;
  if (!use_quaternion && !(rpy_found == 3 && quaternion_found == 0)) {
    throw CsvError(source +
                   ":1: give the orientation as qw,qx,qy,qz or as roll_deg,pitch_deg,yaw_deg "
                   "(all columns of exactly one form)");
  }
  const std::size_t expected_columns = 3 + (use_quaternion ? 4u : 3u);
  if (csv.header().size() != expected_columns) {
    for (std::size_t c = 0; c < csv.header().size(); ++c) {
      bool known = false;
      for (const char* n : position_names) known = known || iequals(csv.header()[c], n);
      for (const char* n : quaternion_names) known = known || iequals(csv.header()[c], n);
      for (const char* n : rpy_names) known = known || iequals(csv.header()[c], n);
      if (!known) {
        throw CsvError(source + ":1: column " + std::to_string(c + 1) + " '" + csv.header()[c] +
                       "': unknown (expected x_mm,y_mm,z_mm and qw,qx,qy,qz or "
                       "roll_deg,pitch_deg,yaw_deg)");
      }
    }
  }
  ToolPath path;
  path.source = source;
  CsvRow row;
  while (csv.next(row)) {
    kinematics::Pose pose;
    for (int k = 0; k < 3; ++k) pose.translation_m(k) = csv.number(row, position[k]) * 1e-3;
    if (use_quaternion) {
      const Eigen::Quaterniond q(csv.number(row, *quaternion[0]), csv.number(row, *quaternion[1]),
                                 csv.number(row, *quaternion[2]), csv.number(row, *quaternion[3]));
      if (std::abs(q.norm() - 1.0) > kQuaternionTolerance) {
        throw CsvError(csv.where(row, *quaternion[0]) + ": quaternion (qw,qx,qy,qz) has length " +
                       format_double(q.norm()) + ", not 1 (within 1e-6)");
      }
      pose.rotation = q.normalized().toRotationMatrix();
    } else {
      pose.rotation = rotation_from_rpy_deg(csv.number(row, *rpy[0]), csv.number(row, *rpy[1]),
                                            csv.number(row, *rpy[2]));
    }
    path.pose.push_back(pose);
  }
  if (path.pose.empty()) throw CsvError(source + ": no points after the header");
  return path;
}

ToolPath polish_raster(const kinematics::Pose& start_end_pose, std::size_t points, double seconds) {
  const hostsim::PolishParams params;
  ToolPath path;
  path.source = "polish raster";
  kinematics::Pose centre = start_end_pose;
  for (int k = 0; k < 3; ++k)
    centre.translation_m(k) += params.centre_offset_m[static_cast<std::size_t>(k)];
  for (std::size_t i = 0; i < points; ++i) {
    const double t = seconds * static_cast<double>(i) / static_cast<double>(points);
    const std::array<double, 3> offset = hostsim::polish_offset_m(params, t);
    kinematics::Pose pose = centre;
    pose.translation_m += kinematics::Vector3(offset[0], offset[1], offset[2]);
    path.pose.push_back(pose);
  }
  return path;
}

std::vector<kinematics::Vector3> feed_directions(const ToolPath& path) {
  const std::size_t n = path.pose.size();
  std::vector<kinematics::Vector3> feed(n, kinematics::Vector3::UnitX());
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t a = i > 0 ? i - 1 : i;
    const std::size_t b = i + 1 < n ? i + 1 : i;
    const kinematics::Vector3 d = path.pose[b].translation_m - path.pose[a].translation_m;
    if (d.norm() > 1e-12) {
      feed[i] = d.normalized();
    } else if (i > 0) {
      feed[i] = feed[i - 1];
    }
  }
  return feed;
}

ToolPath shifted(const ToolPath& path, const kinematics::Vector3& offset_m) {
  ToolPath moved = path;
  for (kinematics::Pose& pose : moved.pose) pose.translation_m += offset_m;
  return moved;
}

}  // namespace stiffis::cli
