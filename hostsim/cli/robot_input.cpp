#include "robot_input.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_presets.h>
#include "hostio/read_file.h"

namespace stiffis::cli {

namespace {

constexpr double kDegreesToRadians = std::numbers::pi / 180.0;

// Shortest text that reads back as `value`: an angle just past a limit must not print as the
// limit itself (%.6g gave "6.28319 rad is outside [-6.28319, 6.28319]").
std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// "q3", "q3_deg": built with snprintf (GCC 12 warns falsely on "q" + std::to_string()).
std::string joint_name(int joint, const char* suffix = "") {
  char name[16];
  std::snprintf(name, sizeof name, "q%d%s", joint, suffix);
  return name;
}

}  // namespace

void add_robot_options(ArgParser& parser) {
  parser.option("robot", "NAME",
                std::string("Universal Robots preset: ") + kinematics::ur_preset_names());
  parser.option("robot-file", "FILE",
                "robot file (any 6R arm in standard DH; see docs/kinematics-and-stiffness.md)");
  parser.flag("degrees", "joint angles in the input are in degrees (default radians)");
}

kinematics::RobotModel load_robot(const ParsedArgs& args) {
  const bool preset = args.has("robot");
  const bool file = args.has("robot-file");
  if (preset == file) {
    throw UsageError(std::string("give exactly one of --robot NAME (") +
                     kinematics::ur_preset_names() + ") or --robot-file FILE");
  }
  if (preset) {
    const std::string name = *args.value("robot");
    const kinematics::RobotModel* model = kinematics::find_ur_preset(name);
    if (model == nullptr) {
      throw UsageError("--robot: unknown preset '" + name +
                       "' (known: " + kinematics::ur_preset_names() + ")");
    }
    return *model;
  }
  const std::string path = *args.value("robot-file");
  std::string text;
  std::string reason;
  if (!hostio::read_file(path, hostio::kRobotFileLimit, text, reason)) {
    throw std::runtime_error(path + ": cannot read robot file: " + reason);
  }
  kinematics::RobotModel model;
  kinematics::RobotFileError error;
  if (!kinematics::parse_robot_file(text, model, error)) {
    char message[512];
    (void)kinematics::format_robot_file_error(error, path, message, sizeof message);
    throw std::runtime_error(message);
  }
  return model;
}

JointColumns find_joint_columns(const CsvReader& in, bool degrees, bool allow_unit_suffix) {
  JointColumns columns;
  bool have_plain = true;
  for (int j = 0; j < 6; ++j) {
    if (!in.find_column(joint_name(j + 1))) have_plain = false;
  }
  if (allow_unit_suffix && !have_plain) {
    for (const char* suffix : {"_deg", "_rad"}) {
      bool all = true;
      for (int j = 0; j < 6; ++j) {
        if (!in.find_column(joint_name(j + 1, suffix))) all = false;
      }
      if (!all) continue;
      const bool named_degrees = std::string_view(suffix) == "_deg";
      if (degrees && !named_degrees) {
        throw UsageError("--degrees given, but the columns q1_rad..q6_rad say radians");
      }
      for (int j = 0; j < 6; ++j) {
        columns.column[static_cast<std::size_t>(j)] = *in.find_column(joint_name(j + 1, suffix));
      }
      columns.to_rad = named_degrees ? kDegreesToRadians : 1.0;
      return columns;
    }
  }
  for (int j = 0; j < 6; ++j) {
    columns.column[static_cast<std::size_t>(j)] = in.require_column(joint_name(j + 1));
  }
  columns.to_rad = degrees ? kDegreesToRadians : 1.0;
  return columns;
}

std::vector<std::size_t> joint_column_list(const JointColumns& columns) {
  return {columns.column.begin(), columns.column.end()};
}

kinematics::JointVector read_joint_angles(const CsvReader& in, const CsvRow& row,
                                          const JointColumns& columns,
                                          const kinematics::RobotModel& robot) {
  kinematics::JointVector q;
  for (std::size_t j = 0; j < 6; ++j) {
    const double value = in.number(row, columns.column[j]);
    const double rad = value * columns.to_rad;
    const kinematics::JointDh& joint = robot.joints[j];
    if (rad < joint.min_rad || rad > joint.max_rad) {
      const bool deg = columns.to_rad != 1.0;
      const double scale = deg ? 1.0 / kDegreesToRadians : 1.0;
      throw CsvError(in.where(row, columns.column[j]) + ": " + number_text(value) +
                     (deg ? " deg" : " rad") + " is outside joint " + std::to_string(j + 1) +
                     "'s limits [" + number_text(joint.min_rad * scale) + ", " +
                     number_text(joint.max_rad * scale) + "]" +
                     (deg ? "" : " (degrees? use --degrees)"));
    }
    q(static_cast<Eigen::Index>(j)) = rad;
  }
  return q;
}

std::vector<double> parse_number_list(std::string_view text, std::size_t count,
                                      std::string_view what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view item = text.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const auto value = to_finite_double(item);
    if (!value) {
      throw UsageError(std::string(what) + ": not a finite number: '" + std::string(item) + "'");
    }
    values.push_back(*value);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  if (values.size() != count) {
    throw UsageError(std::string(what) + ": expected " + std::to_string(count) +
                     " comma-separated numbers, got " + std::to_string(values.size()));
  }
  return values;
}

}  // namespace stiffis::cli
