// `stiffis plan` as a user runs it: the built binary on the polishing raster and on small tool
// path CSVs. Its trajectory must parse with hostsim's own reader and put the TCP where the
// report says (forward kinematics in-process, 1e-9 m: the CSV's %.17g degrees round-trip), keep
// every joint step within the bound, and agree with its report and summary; bad arguments and
// bad rows must be named, with exit 2 and 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>
#include "csv.h"
#include "sim/trajectory.h"
#include "text_files.h"
#include "tree_paths.h"

namespace fs = std::filesystem;

namespace {

using stiffis::kinematics::JointVector;
using stiffis::test::Outcome;
using stiffis::test::read_text;
using stiffis::test::write_text;

using stiffis::test::kSource;
using stiffis::test::kStiffis;
using stiffis::test::scratch;
constexpr double kDeg = std::numbers::pi / 180.0;
// Quick grids keep each run well under a second: 60 raster points 40 ms apart, 36 rotations;
// under sanitizers (the program then runs about 30 times slower) 20 points and 12 rotations.
#ifdef STIFFIS_SANITIZED
constexpr std::size_t kPoints = 20;
constexpr int kRotations = 12;
const std::string kQuick = "plan --robot ur5e --tool 0,100,150 --tool-axis-free -180:180:30 ";
#else
constexpr std::size_t kPoints = 60;
constexpr int kRotations = 36;
const std::string kQuick = "plan --robot ur5e --tool 0,100,150 --tool-axis-free -180:180:10 ";
#endif

// `--raster polish` with `points` points at the same spacing whatever their number.
std::string raster_of(std::size_t points) {
  return "--raster polish --points " + std::to_string(points) + " --seconds " +
         std::to_string(0.04 * static_cast<double>(points)) + " ";
}

Outcome run_stiffis(const fs::path& dir, const std::string& args) {
  const std::string command =
      "cd '" + dir.string() + "' && '" + kStiffis + "' " + args + " </dev/null >stdout 2>stderr";
  return stiffis::test::run_shell(command, dir);
}

std::vector<std::vector<double>> read_report(const fs::path& file) {
  std::istringstream in(read_text(file));
  stiffis::cli::CsvReader csv(in, file.string());
  EXPECT_EQ(csv.header(),
            (std::vector<std::string>{"point", "x_mm", "y_mm", "z_mm", "branch", "tool_axis_deg",
                                      "objective", "baseline_objective", "gain_percent"}));
  std::vector<std::vector<double>> rows;
  stiffis::cli::CsvRow row;
  while (csv.next(row)) {
    std::vector<double> values;
    for (std::size_t c = 0; c < row.fields.size(); ++c) {
      values.push_back(row.fields[c].empty() ? std::nan("") : csv.number(row, c));
    }
    rows.push_back(values);
  }
  return rows;
}

// The arm of kQuick: the ur5e with its head 100 mm off the flange axis, 150 mm out.
stiffis::kinematics::RobotModel ur5e_with_head() {
  stiffis::kinematics::RobotModel robot = *stiffis::kinematics::find_ur_preset("ur5e");
  robot.has_tool = true;
  robot.tool.translation_m = stiffis::kinematics::Vector3(0, 0.1, 0.15);
  return robot;
}

stiffis::kinematics::Chain ur5e_with_tool() {
  stiffis::kinematics::Chain chain;
  EXPECT_EQ(stiffis::kinematics::prepare_chain(ur5e_with_head(), chain).error,
            stiffis::kinematics::ModelError::kNone);
  return chain;
}

JointVector planned_posture(const stiffis::hostsim::Trajectory& t, std::size_t i) {
  JointVector q;
  for (Eigen::Index j = 0; j < 6; ++j) q(j) = t.q_rad[i][static_cast<std::size_t>(j)];
  return q;
}

TEST(CliPlan, RasterTrajectoryPlaysInHostsimAndReachesThePath) {
  const fs::path dir = scratch();
  const Outcome r = run_stiffis(dir, kQuick + raster_of(kPoints) +
                                         "--out plan.csv --report "
                                         "report.csv --plot plan.svg --max-joint-step-deg 8");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // One summary line with both gains.
  const std::regex summary(
      "^plan: " + std::to_string(kPoints) + " points, branch [0-7] \\(baseline [0-7]\\), " +
      std::to_string(kRotations) +
      R"( tool-axis rotations; working stiffness N/mm: min ([0-9.]+) \(baseline ([0-9.]+), [-+][0-9.]+ %\), mean ([0-9.]+) \(baseline ([0-9.]+), [-+][0-9.]+ %\); [0-9]+ candidates .* evaluated in [0-9.]+ s \([12] threads?\), programme [0-9.]+ s\n$)");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(r.out, m, summary)) << r.out;

  std::string error;
  const auto trajectory = stiffis::hostsim::read_csv_trajectory((dir / "plan.csv").string(), error);
  ASSERT_TRUE(trajectory) << error;
  ASSERT_EQ(trajectory->size(), kPoints);
  const auto report = read_report(dir / "report.csv");
  ASSERT_EQ(report.size(), kPoints);

  const stiffis::kinematics::Chain chain = ur5e_with_tool();
  JointVector q_start;
  const auto& posture3 = stiffis::hostsim::study_postures()[2];
  for (Eigen::Index j = 0; j < 6; ++j)
    q_start(j) = posture3.q_deg[static_cast<std::size_t>(j)] * kDeg;
  const stiffis::kinematics::Pose start = stiffis::kinematics::forward_kinematics(chain, q_start);
  double min = 1e300;
  double sum = 0;
  JointVector previous = JointVector::Zero();
  for (std::size_t i = 0; i < kPoints; ++i) {
    const JointVector q = planned_posture(*trajectory, i);
    const stiffis::kinematics::Pose pose = stiffis::kinematics::forward_kinematics(chain, q);
    // The TCP is on the raster point of the report, its z axis the start pose's, and it is
    // turned about that axis by the reported rotation.
    const stiffis::kinematics::Vector3 p(report[i][1], report[i][2], report[i][3]);
    // readme-tests: planner 1e-6
    EXPECT_LT((pose.translation_m * 1e3 - p).norm(), 1e-6) << "point " << i;
    const stiffis::kinematics::Matrix3 turned =
        start.rotation *
        Eigen::AngleAxisd(report[i][5] * kDeg, stiffis::kinematics::Vector3::UnitZ())
            .toRotationMatrix();
    EXPECT_LT((pose.rotation - turned).cwiseAbs().maxCoeff(), 1e-9) << "point " << i;
    if (i > 0) {
      EXPECT_LE((q - previous).cwiseAbs().maxCoeff(), 8 * kDeg + 1e-12) << "point " << i;
    }
    previous = q;
    min = std::min(min, report[i][6]);
    sum += report[i][6];
    EXPECT_NEAR(report[i][8], 100 * (report[i][6] - report[i][7]) / report[i][7], 1e-9);
  }
  EXPECT_NEAR(std::stod(m[1]), min, 0.05 + 1e-9);
  EXPECT_NEAR(std::stod(m[3]), sum / static_cast<double>(kPoints), 0.05 + 1e-9);
  EXPECT_NE(read_text(dir / "plan.svg").find("<svg"), std::string::npos);
}

TEST(CliPlan, ThePlanDoesNotDependOnTheThreadCount) {
  const fs::path dir = scratch();
  ASSERT_EQ(
      run_stiffis(dir, kQuick + raster_of(kPoints / 2) + "--threads 1 --out one.csv").exit_code, 0);
  ASSERT_EQ(
      run_stiffis(dir, kQuick + raster_of(kPoints / 2) + "--threads 2 --out two.csv").exit_code, 0);
  EXPECT_EQ(read_text(dir / "one.csv"), read_text(dir / "two.csv"));
  EXPECT_FALSE(read_text(dir / "one.csv").empty());
}

// A 20-point line in front of the arm, written with both orientation forms.
void write_line_paths(const fs::path& dir) {
  const double roll = 180, pitch = 0, yaw = 30;
  const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw * kDeg, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch * kDeg, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll * kDeg, Eigen::Vector3d::UnitX()));
  std::ostringstream quaternion;
  std::ostringstream rpy;
  quaternion.precision(17);
  rpy.precision(17);
  quaternion << "x_mm,y_mm,z_mm,qw,qx,qy,qz\n";
  rpy << "yaw_deg,x_mm,y_mm,z_mm,roll_deg,pitch_deg\n";  // any column order
  for (int i = 0; i < 20; ++i) {
    const double x = -450 + 5.0 * i;
    quaternion << x << ",-150,200," << q.w() << "," << q.x() << "," << q.y() << "," << q.z()
               << "\n";
    rpy << yaw << "," << x << ",-150,200," << roll << "," << pitch << "\n";
  }
  write_text(dir / "quaternion.csv", quaternion.str());
  write_text(dir / "rpy.csv", rpy.str());
}

TEST(CliPlan, QuaternionAndRollPitchYawPathsGiveTheSamePlan) {
  const fs::path dir = scratch();
  write_line_paths(dir);
  const Outcome a = run_stiffis(dir, kQuick + "--path quaternion.csv --out a.csv");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Outcome b = run_stiffis(dir, kQuick + "--path rpy.csv --out b.csv");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  std::string error;
  const auto ta = stiffis::hostsim::read_csv_trajectory((dir / "a.csv").string(), error);
  const auto tb = stiffis::hostsim::read_csv_trajectory((dir / "b.csv").string(), error);
  ASSERT_TRUE(ta && tb) << error;
  ASSERT_EQ(ta->size(), 20u);
  ASSERT_EQ(tb->size(), 20u);
  for (std::size_t i = 0; i < 20; ++i) {
    for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(ta->q_rad[i][j], tb->q_rad[i][j], 1e-9);
  }
}

// The per-point force: the report's objective at each planned posture must be the kernel's under
// the force the options describe, computed here from the trajectory (normal:N along -z of the
// tool) and from the report's positions (feed:N against the central difference of the path).
TEST(CliPlan, TheForceFollowsTheToolAxisOrTheFeed) {
  const fs::path dir = scratch();
  const std::size_t points = kPoints / 3;
  for (const std::string mode : {"normal", "feed"}) {
    SCOPED_TRACE(mode);
    const Outcome r = run_stiffis(
        dir, kQuick + raster_of(points) + "--force " + mode + ":40 --objective " +
                 (mode == "feed" ? "normal" : "working") + " --out p.csv --report r.csv");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::string error;
    const auto trajectory = stiffis::hostsim::read_csv_trajectory((dir / "p.csv").string(), error);
    ASSERT_TRUE(trajectory) << error;
    const auto report = read_report(dir / "r.csv");
    ASSERT_EQ(report.size(), points);
    const stiffis::kinematics::Chain chain = ur5e_with_tool();
    for (std::size_t i = 1; i + 1 < points; ++i) {
      const JointVector q = planned_posture(*trajectory, i);
      const stiffis::kinematics::Vector3 tool_axis =
          stiffis::kinematics::forward_kinematics(chain, q).rotation.col(2);
      stiffis::stiffness::Settings settings;
      stiffis::kinematics::Vector3 force = -40 * tool_axis;
      if (mode == "feed") {
        const stiffis::kinematics::Vector3 ahead(report[i + 1][1], report[i + 1][2],
                                                 report[i + 1][3]);
        const stiffis::kinematics::Vector3 behind(report[i - 1][1], report[i - 1][2],
                                                  report[i - 1][3]);
        force = -40 * (ahead - behind).normalized();
      }
      settings.working_wrench << force, stiffis::kinematics::Vector3::Zero();
      settings.surface_normal = tool_axis;
      stiffis::stiffness::Model model;
      ASSERT_TRUE(
          stiffis::stiffness::prepare_model(ur5e_with_head(), settings, model).settings_valid);
      stiffis::stiffness::Workspace ws;
      stiffis::stiffness::Output out;
      ASSERT_NE(stiffis::stiffness::compute(model, ws, q, out),
                stiffis::stiffness::Status::kRejectedOutOfLimits);
      const double expected =
          mode == "feed" ? out.normal_stiffness_n_per_mm : out.working_stiffness_n_per_mm;
      // The same kernel; the posture read back from degrees and the feed from millimetres.
      EXPECT_NEAR(report[i][6], expected, 1e-9 * expected) << "point " << i;
    }
  }
}

TEST(CliPlan, APlacementGridKeepsTheBestPlacement) {
  const fs::path dir = scratch();
  const std::string run = kQuick + raster_of(kPoints / 3) + "--out p.csv ";
  const Outcome here = run_stiffis(dir, run + "--report here.csv");
  ASSERT_EQ(here.exit_code, 0) << here.err;
  const Outcome grid = run_stiffis(dir, run + "--report grid.csv --place 40,0 --place-step 40");
  ASSERT_EQ(grid.exit_code, 0) << grid.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(grid.out, m, std::regex("; placement (-?[0-9.]+),(-?[0-9.]+) mm;")))
      << grid.out;
  const double dx = std::stod(m[1]);
  EXPECT_TRUE(dx == -40 || dx == 0 || dx == 40) << dx;
  EXPECT_EQ(std::stod(m[2]), 0);
  const auto a = read_report(dir / "here.csv");
  const auto b = read_report(dir / "grid.csv");
  ASSERT_EQ(a.size(), b.size());
  double min_here = 1e300;
  double min_grid = 1e300;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(b[i][1] - a[i][1], dx, 1e-9);  // the path moved by the placement
    EXPECT_NEAR(b[i][2], a[i][2], 1e-9);
    EXPECT_EQ(b[i][7], a[i][7]);  // the baseline stays at the part's own place
    min_here = std::min(min_here, a[i][6]);
    min_grid = std::min(min_grid, b[i][6]);
  }
  EXPECT_GE(min_grid, min_here);  // the grid holds the part's own place
}

TEST(CliPlan, StabilityObjectiveUsesTheRuleFile) {
  const fs::path dir = scratch();
  const Outcome r = run_stiffis(dir, kQuick + raster_of(kPoints / 3) +
                                         "--objective stability "
                                         "--rules '" +
                                         kSource + "/rules/ur5e_stability.fcl' --out s.csv");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("; stability: min "), std::string::npos) << r.out;
}

struct BadCase {
  std::string args;
  int exit_code;
  std::string message;
};

TEST(CliPlan, BadArgumentsAndRowsAreNamed) {
  const fs::path dir = scratch();
  write_line_paths(dir);
  write_text(dir / "bad_quaternion.csv",
             "x_mm,y_mm,z_mm,qw,qx,qy,qz\n-450,-150,200,1,0,0,0\n"
             "-445,-150,200,0.9,0,0,0\n");
  write_text(dir / "mixed.csv", "x_mm,y_mm,z_mm,qw,qx,qy,qz,roll_deg\n1,2,3,1,0,0,0,0\n");
  write_text(dir / "extra.csv", "x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg,speed\n1,2,3,0,0,0,1\n");
  write_text(dir / "far.csv", "x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n5000,0,0,0,0,0\n");
  const std::string raster = "--raster polish --points 10 --out o.csv ";
  const BadCase cases[] = {
      {kQuick + "--raster polish", 2, "--out FILE (the trajectory CSV) is required"},
      {kQuick + raster + "--frobnicate", 2, "unknown flag '--frobnicate'"},
      {kQuick + raster + "--path rpy.csv", 2, "give exactly one of --path FILE or --raster polish"},
      {kQuick + "--raster spiral --out o.csv", 2, "--raster: unknown 'spiral' (polish)"},
      {"plan --robot ur5e --tool-axis-free 10:0:5 " + raster, 2,
       "--tool-axis-free: MAX 0 below MIN"},
      {"plan --robot ur5e --tool-axis-free 0:10 " + raster, 2,
       "--tool-axis-free: expected MIN:MAX:STEP in degrees, got '0:10'"},
      {"plan --robot ur5e --tool-axis-free 0:360:0.1 " + raster, 2,
       "--tool-axis-free: 3600 rotations, at most 720"},
      {kQuick + raster + "--objective stiffest", 2,
       "--objective: unknown 'stiffest' (working, normal, min, stability)"},
      {kQuick + raster + "--objective stability", 2, "--objective stability needs --rules FILE"},
      {kQuick + raster + "--aggregate median", 2, "--aggregate: unknown 'median' (min, mean)"},
      {kQuick + raster + "--max-joint-step-deg 0", 2, "--max-joint-step-deg: must be > 0"},
      {kQuick + raster + "--force feed:-3", 2, "--force feed:N: N must be >= 0"},
      {kQuick + raster + "--plot p.gif", 2, "--plot p.gif: expected a .svg or .png file"},
      {kQuick + "--path bad_quaternion.csv --out o.csv", 1,
       "bad_quaternion.csv:3: column 4 'qw': quaternion (qw,qx,qy,qz) has length 0.9"},
      {kQuick + "--path mixed.csv --out o.csv", 1,
       "mixed.csv:1: give the orientation as qw,qx,qy,qz or as roll_deg,pitch_deg,yaw_deg"},
      {kQuick + "--path extra.csv --out o.csv", 1, "extra.csv:1: column 7 'speed': unknown"},
      {kQuick + "--path . --out o.csv", 1, ".: cannot read: is a directory"},
      {kQuick + "--path far.csv --out o.csv", 1,
       "no feasible plan: far.csv:2 (point 0): no branch and tool-axis rotation reaches it"},
  };
  const Outcome help = run_stiffis(dir, "plan --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_EQ(help.out.rfind("usage: stiffis plan", 0), 0u) << help.out;
  for (const BadCase& c : cases) {
    const Outcome r = run_stiffis(dir, c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.csv")) << c.args;  // nothing written on a refusal
  }
}

}  // namespace
