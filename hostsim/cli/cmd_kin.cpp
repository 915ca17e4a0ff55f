// `stiffis kin --robot NAME|--robot-file FILE [--degrees] < q.csv`: forward kinematics and the
// base-frame Jacobian per posture, as CSV.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <stiffis/kinematics/chain.h>
#include <stiffis/kinematics/forward_kinematics.h>
#include "args.h"
#include "commands.h"
#include "csv.h"
#include "robot_input.h"

namespace stiffis::cli {

namespace {

constexpr const char* kEpilog =
    R"(Reads CSV on stdin with columns q1..q6 (radians, or degrees with --degrees; no other
columns), one posture per row. Writes CSV on stdout, numbers as %.17g, columns exactly:
  q1..q6          the angles as read (the input's text, unchanged)
  x, y, z         end frame origin in the base frame, m (flange, or TCP if the robot file has a
                  tool)
  r11 .. r33      end frame rotation, row-major (r11 r12 r13 is the first row)
  J11 .. J66      geometric Jacobian in the base frame, reference point the end frame origin:
                  Jrc, row r = vx vy vz wx wy wz (m/rad, rad/rad), column c = joint 1..6
Each row is checked completely (numbers finite, angles within the robot's joint limits) before
it is written; a bad row stops the run with its line and column (exit 1), the rows before it
already written.
Exit status: 0 ok, 1 bad robot file or input row, 2 usage error.
Example:
  printf 'q1,q2,q3,q4,q5,q6\n0,-90,90,-90,-90,0\n' | stiffis kin --robot ur5e --degrees)";

// Column names built with snprintf: GCC 12 warns falsely (-Wrestrict) on "r" + to_string().
std::string indexed(char prefix, int first, int second = 0) {
  char name[8];
  if (second == 0) {
    std::snprintf(name, sizeof name, "%c%d", prefix, first);
  } else {
    std::snprintf(name, sizeof name, "%c%d%d", prefix, first, second);
  }
  return name;
}

std::vector<std::string> header() {
  std::vector<std::string> names;
  for (int j = 1; j <= 6; ++j) names.push_back(indexed('q', j));
  for (const char* axis : {"x", "y", "z"}) names.emplace_back(axis);
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) names.push_back(indexed('r', r, c));
  for (int r = 1; r <= 6; ++r)
    for (int c = 1; c <= 6; ++c) names.push_back(indexed('J', r, c));
  return names;
}

}  // namespace

int run_kin(int argc, char** argv) {
  ArgParser parser("stiffis kin", "--robot NAME|--robot-file FILE [--degrees] < q.csv",
                   "Forward kinematics (pose) and the base-frame geometric Jacobian of every "
                   "posture read from CSV on stdin.");
  add_robot_options(parser);
  parser.epilog(kEpilog);
  return run_command(parser, argc, argv, [](const ParsedArgs& args) {
    const kinematics::RobotModel robot = load_robot(args);
    kinematics::Chain chain;
    const kinematics::ModelCheck check = kinematics::prepare_chain(robot, chain);
    if (check.error != kinematics::ModelError::kNone) {
      throw std::runtime_error(std::string("robot model invalid: ") + to_string(check.error));
    }
    CsvReader in(std::cin, "stdin");
    const JointColumns columns = find_joint_columns(in, args.has("degrees"));
    if (in.header().size() != 6) {
      throw CsvError("stdin:1: expected exactly the columns q1..q6, got " +
                     std::to_string(in.header().size()) + " columns");
    }
    CsvWriter out(std::cout, true);
    out.row(header());
    CsvRow row;
    while (in.next(row)) {
      const kinematics::JointVector q = read_joint_angles(in, row, columns, robot);
      kinematics::JointFrames frames;
      kinematics::Jacobian jacobian;
      kinematics::pose_and_jacobian(chain, q, frames, jacobian);
      // The text of the fields, not the parsed numbers: "as read" (0.5e0 stays 0.5e0).
      for (std::size_t j = 0; j < 6; ++j)
        out.field(std::string_view(row.fields[columns.column[j]]));
      for (int i = 0; i < 3; ++i) out.field(frames.end.translation_m(i));
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) out.field(frames.end.rotation(r, c));
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 6; ++c) out.field(jacobian(r, c));
      out.end_row();
    }
    return 0;
  });
}

}  // namespace stiffis::cli
