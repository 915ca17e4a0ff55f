#pragma once
// The tool paths `stiffis plan` plans: end-frame poses (TCP, or flange without a tool) in the
// base frame, read from CSV or generated as hostsim's polishing raster. Host tool: std::vector,
// iostreams, exceptions (CsvError names the line and column).
//
// CSV columns (header names, any order, other columns refused):
//   x_mm, y_mm, z_mm                      TCP position, base frame, mm
//   then either qw, qx, qy, qz            orientation as a unit quaternion (w first; within
//                                         1e-6 of unit length, else the row is refused)
//   or roll_deg, pitch_deg, yaw_deg       R = Rz(yaw) Ry(pitch) Rx(roll) (fixed axes x, y, z:
//                                         ROS/URDF rpy), degrees
// The tool axis is the end frame's z; the planner turns the frame about it.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include <stiffis/kinematics/types.h>

namespace stiffis::cli {

/// Poses along a path, and where they came from (for messages).
struct ToolPath {
  std::vector<kinematics::Pose> pose;  ///< end frame per point, base frame
  std::string source;                  ///< file name or "polish raster"
};

/// R = Rz(yaw) Ry(pitch) Rx(roll), angles in degrees (the CSV's and --tool's convention).
[[nodiscard]] kinematics::Matrix3 rotation_from_rpy_deg(double roll, double pitch, double yaw);

/// Reads a tool path CSV (columns above). CsvError "source:line: column N 'name': ..." on a bad
/// field, a missing or unknown column, both or neither orientation forms, or no rows.
[[nodiscard]] ToolPath read_tool_path_csv(std::istream& in, const std::string& source);

/// hostsim's polishing raster (hostsim/sim/trajectory.h, PolishParams defaults): the end frame
/// keeps the orientation of `start_end_pose`, its position moves the default centre offset away
/// and follows the raster; `points` points evenly over `seconds` (t = i seconds / points).
[[nodiscard]] ToolPath polish_raster(const kinematics::Pose& start_end_pose, std::size_t points,
                                     double seconds);

/// Unit direction of motion at every point (central differences; one-sided at the ends); the
/// previous direction (or base x) where the path stands still.
[[nodiscard]] std::vector<kinematics::Vector3> feed_directions(const ToolPath& path);

/// The path moved by `offset_m` (base frame): a part placed elsewhere on the table.
[[nodiscard]] ToolPath shifted(const ToolPath& path, const kinematics::Vector3& offset_m);

}  // namespace stiffis::cli
