#pragma once
// What `stiffis kin`, `stiffis stiffness` and `stiffis calibrate` share: choosing the robot
// (--robot PRESET | --robot-file FILE), reading joint angles from CSV columns (rad, or deg with
// --degrees) with limit checks that name the row and column, and comma-separated number lists.
// Host tool: std::string, exceptions (UsageError exit 2, CsvError / runtime_error exit 1).

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <stiffis/kinematics/robot_model.h>
#include "args.h"
#include "csv.h"

namespace stiffis::cli {

/// Declares --robot, --robot-file and --degrees.
void add_robot_options(ArgParser& parser);

/// The robot of --robot NAME (a UR preset) or --robot-file FILE (exactly one of them).
/// UsageError when neither or both are given or the preset is unknown; std::runtime_error
/// "FILE:LINE: ..." when the robot file is unreadable or invalid.
[[nodiscard]] kinematics::RobotModel load_robot(const ParsedArgs& args);

/// Columns of the six joint angles in a CSV header and the factor to radians.
struct JointColumns {
  std::array<std::size_t, 6> column{};  ///< 0-based column of q1..q6
  double to_rad = 1.0;                  ///< 1 for radians, pi/180 for degrees
};

/// Finds columns `q1`..`q6` (unit: degrees when `degrees`, else radians); with `allow_unit_suffix`
/// also `q1_deg`.. / `q1_rad`.. (the unit then comes from the name; --degrees with `_rad` columns
/// is a UsageError). CsvError naming the missing column otherwise.
[[nodiscard]] JointColumns find_joint_columns(const CsvReader& in, bool degrees,
                                              bool allow_unit_suffix = false);

/// Names of the joint-angle columns found (for "unknown column" checks).
[[nodiscard]] std::vector<std::size_t> joint_column_list(const JointColumns& columns);

/// The six angles of `row` in radians, each checked finite and within the robot's joint
/// limits; CsvError "source:line: column N 'q3': 7.5 rad is outside joint 3's limits [..]".
[[nodiscard]] kinematics::JointVector read_joint_angles(const CsvReader& in, const CsvRow& row,
                                                        const JointColumns& columns,
                                                        const kinematics::RobotModel& robot);

/// Parses "a,b,c" into exactly `count` finite numbers; UsageError naming `what` otherwise.
[[nodiscard]] std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                                    std::string_view what);

}  // namespace stiffis::cli
