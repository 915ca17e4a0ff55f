// `stiffis kin`, `stiffis stiffness` and `stiffis calibrate` as a user runs them: the built
// binary on small CSVs. Values are compared EXACTLY with the in-process kernel (the CLI prints
// %.17g, which round-trips a double, and runs the same code); headers are compared verbatim;
// bad input must name line and column, exit non-zero, and leave no partial row on stdout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur5e_joint_stiffness.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/stiffness/kernel.h>
#include <stiffis/text/robot_file_writer.h>
#include "allocation_counter.h"

namespace {

using stiffis::kinematics::JointVector;

struct Invocation {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scratch(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return std::string(STIFFIS_BINARY_DIR) + "/tests/cli_robot/" + info->name() + "." + name;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs `stiffis ARGS < stdin_text` and captures both streams and the exit code.
Invocation stiffis(const std::string& args, const std::string& stdin_text = "") {
  const std::string in = scratch("stdin");
  const std::string out = scratch("stdout");
  const std::string err = scratch("stderr");
  write_file(in, stdin_text);
  const std::string command = std::string(STIFFIS_BINARY_DIR) + "/bin/stiffis " + args + " < '" +
                              in + "' > '" + out + "' 2> '" + err + "'";
  const int status = std::system(command.c_str());
  Invocation run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = read_all(out);
  run.err = read_all(err);
  return run;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream s(text);
  while (std::getline(s, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result = split(text, '\n');
  if (!result.empty() && result.back().empty()) result.pop_back();
  return result;
}

double number(const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  EXPECT_EQ(*end, '\0') << "not a number: '" << text << "'";
  return value;
}

// A few regular postures, degrees, as a user types them.
const char* const kPosturesDeg[] = {"0,-90,90,-90,-90,0", "-4.62,44.72,-2.26,40.28,60.17,12.15",
                                    "30,-60,100,-120,45,270", "-170.5,-10,-35,15,-95,-359"};

std::string q_header() {
  return "q1,q2,q3,q4,q5,q6\n";
}

JointVector parse_q(const std::string& row, double to_rad) {
  const std::vector<std::string> fields = split(row, ',');
  JointVector q;
  for (int j = 0; j < 6; ++j) q(j) = number(fields[static_cast<std::size_t>(j)]) * to_rad;
  return q;
}

constexpr double kDeg = std::numbers::pi / 180.0;

std::string expected_kin_header() {
  std::string h = "q1,q2,q3,q4,q5,q6,x,y,z";
  for (int r = 1; r <= 3; ++r)
    for (int c = 1; c <= 3; ++c) h += ",r" + std::to_string(r) + std::to_string(c);
  for (int r = 1; r <= 6; ++r)
    for (int c = 1; c <= 6; ++c) h += ",J" + std::to_string(r) + std::to_string(c);
  return h;
}

void expect_kin_rows_match(const Invocation& run, const std::vector<std::string>& input_rows,
                           const stiffis::kinematics::RobotModel& robot, double to_rad) {
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> out = lines(run.out);
  ASSERT_EQ(out.size(), input_rows.size() + 1);
  EXPECT_EQ(out[0], expected_kin_header());
  stiffis::kinematics::Chain chain;
  ASSERT_EQ(stiffis::kinematics::prepare_chain(robot, chain).error,
            stiffis::kinematics::ModelError::kNone);
  for (std::size_t r = 0; r < input_rows.size(); ++r) {
    const JointVector q = parse_q(input_rows[r], to_rad);
    stiffis::kinematics::JointFrames frames;
    stiffis::kinematics::Jacobian j;
    stiffis::kinematics::pose_and_jacobian(chain, q, frames, j);
    const std::vector<std::string> f = split(out[r + 1], ',');
    ASSERT_EQ(f.size(), 6u + 3u + 9u + 36u);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(number(f[i]), number(split(input_rows[r], ',')[i]));
    }
    for (int i = 0; i < 3; ++i)
      EXPECT_EQ(number(f[6 + static_cast<std::size_t>(i)]), frames.end.translation_m(i));
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        EXPECT_EQ(number(f[9 + static_cast<std::size_t>(3 * a + b)]), frames.end.rotation(a, b));
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        EXPECT_EQ(number(f[18 + static_cast<std::size_t>(6 * a + b)]), j(a, b))
            << "J" << a + 1 << b + 1 << " row " << r + 1;
  }
}

TEST(CliKin, ColumnsAndValuesEqualTheKernelInDegrees) {
  std::string input = q_header();
  std::vector<std::string> rows;
  for (const char* p : kPosturesDeg) {
    input += std::string(p) + "\n";
    rows.emplace_back(p);
  }
  expect_kin_rows_match(stiffis("kin --robot ur5e --degrees", input), rows,
                        *stiffis::kinematics::find_ur_preset("ur5e"), kDeg);
}

TEST(CliKin, RadiansEveryPresetAndCrlfInput) {
  const std::vector<std::string> rows = {"0.1,-1.2,1.3,-0.4,0.5,2.6", "-3,2.5,-1,0.7,-2.2,6.2"};
  for (const auto& preset : stiffis::kinematics::ur_presets()) {
    const std::string name(preset.name_view());
    expect_kin_rows_match(stiffis("kin --robot " + name,
                                  "q1,q2,q3,q4,q5,q6\r\n" + rows[0] + "\r\n" + rows[1] + "\r\n"),
                          rows, preset, 1.0);
  }
}

TEST(CliKin, RobotFileGivesTheSameAsThePreset) {
  const auto& ur5e = *stiffis::kinematics::find_ur_preset("ur5e");
  char text[4096];
  ASSERT_LT(stiffis::kinematics::write_robot_file(ur5e, text, sizeof text),
            static_cast<int>(sizeof text));
  const std::string path = scratch("robot");
  write_file(path, text);
  const std::string input = q_header() + kPosturesDeg[2] + "\n";
  const Invocation from_file = stiffis("kin --robot-file '" + path + "' --degrees", input);
  const Invocation from_preset = stiffis("kin --robot ur5e --degrees", input);
  ASSERT_EQ(from_file.exit_code, 0) << from_file.err;
  EXPECT_EQ(from_file.out, from_preset.out);
}

TEST(CliKin, BadRowNamesLineAndColumnAndLeavesNoPartialRow) {
  const Invocation run =
      stiffis("kin --robot ur5e", q_header() + "0,0,1,0,1,0\n0,abc,1,0,1,0\n0,0,1,0,1,0\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:3: column 2 'q2': not a number: 'abc'"), std::string::npos)
      << run.err;
  const std::vector<std::string> out = lines(run.out);
  ASSERT_EQ(out.size(), 2u);  // header and the good first row, nothing of the bad one
  EXPECT_EQ(split(out[1], ',').size(), 54u);
  EXPECT_EQ(run.out.back(), '\n');
}

TEST(CliKin, OutOfLimitAngleNamesTheJointAndHintsAtDegrees) {
  const Invocation run = stiffis("kin --robot ur5e", q_header() + "0,0,45,0,1,0\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:2: column 3 'q3': 45 rad is outside joint 3's limits"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("--degrees"), std::string::npos);
  EXPECT_EQ(lines(run.out).size(), 1u);
}

// An angle one ulp past 2 pi printed as "6.28319 rad is outside [-6.28319, 6.28319]": the
// numbers now read back exactly, so the message shows the difference.
TEST(CliKin, OutOfLimitMessageShowsEnoughDigitsToSeeTheDifference) {
  const Invocation run = stiffis("kin --robot ur5e", q_header() + "6.283185307179587,0,1,0,1,0\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:2: column 1 'q1': 6.283185307179587 rad is outside joint 1's "
                         "limits [-6.283185307179586, 6.283185307179586]"),
            std::string::npos)
      << run.err;
}

TEST(CliKin, HeaderAndFieldCountErrors) {
  Invocation run = stiffis("kin --robot ur5e", "q1,q2,q3,q4,q5\n0,0,1,0,1\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("no column 'q6'"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
  run = stiffis("kin --robot ur5e", "q1,q2,q3,q4,q5,q6,t\n0,0,1,0,1,0,3\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("exactly the columns q1..q6"), std::string::npos) << run.err;
  run = stiffis("kin --robot ur5e", q_header() + "0,0,1,0,1,0\n0,0,1\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:3:"), std::string::npos) << run.err;
  EXPECT_EQ(lines(run.out).size(), 2u);
}

TEST(CliKin, UsageErrorsAndHelp) {
  EXPECT_EQ(stiffis("kin --robot ur5e --bogus", q_header()).exit_code, 2);
  Invocation run = stiffis("kin", q_header());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--robot"), std::string::npos);
  run = stiffis("kin --robot ur7", q_header());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("ur5e"), std::string::npos) << run.err;  // lists the known presets
  EXPECT_EQ(stiffis("kin --robot ur5e --robot-file x", q_header()).exit_code, 2);
  run = stiffis("kin --help");
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_NE(run.out.find("J11 .. J66"), std::string::npos);
  run = stiffis("kin --robot-file /nonexistent/robot", q_header());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("/nonexistent/robot"), std::string::npos);
}

TEST(CliKin, BadRobotFileNamesFileAndLine) {
  const std::string path = scratch("robot");
  write_file(path, "stiffis-robot 1\nname arm\nlength-unit furlong\n");
  const Invocation run = stiffis("kin --robot-file '" + path + "'", q_header());
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(path + ":3:"), std::string::npos) << run.err;
}

// ---- stiffness ----

const char* const kStiffnessColumns =
    "dx_mm,dy_mm,dz_mm,deflection_mm,working_stiffness_n_per_mm,force_stiffness_n_per_mm,"
    "normal_stiffness_n_per_mm,min_stiffness_n_per_mm,max_stiffness_n_per_mm,condition_number,"
    "manipulability_m3,elbow_sin,wrist_sin,shoulder_radius_m,det_j,singular,flags";

void expect_stiffness_rows_match(const Invocation& run, const std::vector<std::string>& input_rows,
                                 const stiffis::kinematics::RobotModel& robot,
                                 const stiffis::stiffness::Settings& settings, double to_rad) {
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> out = lines(run.out);
  ASSERT_EQ(out.size(), input_rows.size() + 1);
  EXPECT_EQ(out[0], std::string("q1,q2,q3,q4,q5,q6,") + kStiffnessColumns);
  stiffis::stiffness::Model model;
  ASSERT_EQ(stiffis::stiffness::prepare_model(robot, settings, model).robot.error,
            stiffis::kinematics::ModelError::kNone);
  for (std::size_t r = 0; r < input_rows.size(); ++r) {
    stiffis::stiffness::Workspace ws;
    stiffis::stiffness::Output o;
    const auto status = stiffis::stiffness::compute(model, ws, parse_q(input_rows[r], to_rad), o);
    ASSERT_TRUE(status == stiffis::stiffness::Status::kOk ||
                status == stiffis::stiffness::Status::kNearSingular);
    const std::vector<std::string> f = split(out[r + 1], ',');
    ASSERT_EQ(f.size(), 6u + 17u) << out[r + 1];
    const double expected[] = {o.deflection(0) * 1e3,
                               o.deflection(1) * 1e3,
                               o.deflection(2) * 1e3,
                               o.deflection_mm,
                               o.working_stiffness_n_per_mm,
                               o.force_direction_stiffness_n_per_mm,
                               o.normal_stiffness_n_per_mm,
                               o.min_stiffness_n_per_mm,
                               o.max_stiffness_n_per_mm,
                               o.condition_number,
                               o.manipulability,
                               o.singularity.elbow_sin,
                               o.singularity.wrist_sin,
                               o.singularity.shoulder_radius_m,
                               o.singularity.determinant};
    for (std::size_t i = 0; i < std::size(expected); ++i) {
      EXPECT_EQ(number(f[6 + i]), expected[i]) << split(out[0], ',')[6 + i] << " row " << r + 1;
      EXPECT_TRUE(std::isfinite(number(f[6 + i])));
    }
    EXPECT_EQ(f[21], (o.flags & stiffis::stiffness::kFlagNearSingular) ? "1" : "0");
  }
}

TEST(CliStiffness, DefaultsAreTheStudyLoadAndThePresetStiffness) {
  std::string input = q_header();
  std::vector<std::string> rows;
  for (const char* p : kPosturesDeg) {
    input += std::string(p) + "\n";
    rows.emplace_back(p);
  }
  expect_stiffness_rows_match(stiffis("stiffness --robot ur5e --degrees", input), rows,
                              *stiffis::kinematics::find_ur_preset("ur5e"),
                              stiffis::stiffness::Settings{}, kDeg);
}

TEST(CliStiffness, OptionsReachTheKernel) {
  const std::vector<std::string> rows = {kPosturesDeg[0], kPosturesDeg[2]};
  const std::string input = q_header() + rows[0] + "\n" + rows[1] + "\n";
  auto robot = *stiffis::kinematics::find_ur_preset("ur10e");
  robot.set_joint_stiffness((JointVector() << 1e5, 2e5, 3e5, 4e4, 5e4, 6e4).finished());
  stiffis::stiffness::Settings settings;
  settings.working_wrench << 10, 20, -30, 0, 0, 0;
  settings.surface_normal = stiffis::kinematics::Vector3(0, 0, 2);
  settings.complementary_stiffness = true;
  expect_stiffness_rows_match(
      stiffis("stiffness --robot ur10e --degrees --joint-stiffness 1e5,2e5,3e5,4e4,5e4,6e4 "
              "--force 10,20,-30 --normal 0,0,2 --cct",
              input),
      rows, robot, settings, kDeg);
}

TEST(CliStiffness, NearSingularPostureIsFlaggedAndFinite) {
  const Invocation run =
      stiffis("stiffness --robot ur5e --degrees", q_header() + "0,-90,0,-90,0,0\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<std::string> f = split(lines(run.out)[1], ',');
  EXPECT_EQ(f[21], "1");
  EXPECT_NE(f[22].find("elbow"), std::string::npos) << f[22];
  EXPECT_NE(f[22].find("wrist"), std::string::npos) << f[22];
  for (std::size_t i = 6; i < 21; ++i) EXPECT_TRUE(std::isfinite(number(f[i]))) << i;
}

TEST(CliStiffness, ExtraColumnsPassThrough) {
  const Invocation run =
      stiffis("stiffness --robot ur5e --degrees",
              "id,q1,q2,q3,q4,q5,q6\n\"posture, one\",-4.62,44.72,-2.26,40.28,60.17,12.15\n");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(lines(run.out)[0], std::string("id,q1,q2,q3,q4,q5,q6,") + kStiffnessColumns);
  EXPECT_EQ(lines(run.out)[1].rfind("\"posture, one\",", 0), 0u);
}

TEST(CliStiffness, BadOptionsAreUsageErrors) {
  const std::string input = q_header() + kPosturesDeg[0] + "\n";
  Invocation run = stiffis("stiffness --robot ur5e --joint-stiffness 1,2,3,4,5", input);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("expected 6"), std::string::npos) << run.err;
  run = stiffis("stiffness --robot ur5e --joint-stiffness 1,2,3,4,5,-6", input);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("joint 6"), std::string::npos) << run.err;
  EXPECT_EQ(stiffis("stiffness --robot ur5e --force 1,x,3", input).exit_code, 2);
  EXPECT_EQ(stiffis("stiffness --robot ur5e --normal 0,0,0", input).exit_code, 2);
  EXPECT_EQ(stiffis("stiffness --robot ur5e --frobnicate", input).exit_code, 2);
  run = stiffis("stiffness --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const std::string& column : split(kStiffnessColumns, ',')) {
    EXPECT_NE(run.out.find(column), std::string::npos) << column << " undocumented";
  }
}

TEST(CliStiffness, BadRowStopsWithLineAndColumn) {
  const Invocation run =
      stiffis("stiffness --robot ur5e --degrees", q_header() + kPosturesDeg[0] + "\n1,2,3,4,5,\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:3: column 6 'q6': empty field"), std::string::npos) << run.err;
  EXPECT_EQ(lines(run.out).size(), 2u);
}

// ---- calibrate ----

std::vector<double> joint_stiffness_line(const std::string& report) {
  const std::string key = "--joint-stiffness ";
  const std::size_t at = report.rfind(key);
  EXPECT_NE(at, std::string::npos) << report;
  if (at == std::string::npos) return {};
  const std::string values =
      report.substr(at + key.size(), report.find('\n', at) - at - key.size());
  std::vector<double> k;
  for (const std::string& v : split(values, ',')) k.push_back(number(v));
  return k;
}

TEST(CliCalibrate, StudyFileReproducesThePreset) {
  const Invocation run = stiffis(std::string("calibrate ") + STIFFIS_SOURCE_DIR +
                                 "/rules/calibration/ur5e_study_fea.csv --groups 1-3,4-6");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<double> k = joint_stiffness_line(run.out);
  ASSERT_EQ(k.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NEAR(k[j] / stiffis::kinematics::kUr5eJointStiffnessNmPerRad[j], 1.0, 1e-5);
  }
  EXPECT_NE(run.out.find("unknowns 2, equations 5, independent 2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("rms residual: 0.00956"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("posture 5"), std::string::npos);
  EXPECT_NE(run.out.find("warning: joints 4,5,6 are not determined"), std::string::npos) << run.out;
}

TEST(CliCalibrate, StudyFileUngroupedIsRefusedNamingJointSix) {
  const Invocation run = stiffis(std::string("calibrate ") + STIFFIS_SOURCE_DIR +
                                 "/rules/calibration/ur5e_study_fea.csv");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("joint 6"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--groups 1-3,4-6"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
}

TEST(CliCalibrate, FewerRecordsThanUnknownsSaysHowManyMore) {
  const Invocation run = stiffis("calibrate - --groups 1,2,3,4-6",
                                 "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,d_mm\n"
                                 "0,-1,1.5,-1,1,0,0,-50,0,0.04\n"
                                 "0.5,-1.2,1.2,-0.5,1.3,0,0,-50,0,0.05\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("4 unknowns"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("add at least 2 more records"), std::string::npos) << run.err;
}

TEST(CliCalibrate, VectorsThroughCsvRecoverKnownStiffnessExactly) {
  // Deflections written by the kernel for a known two-size arm, read back by the CLI.
  const JointVector truth = (JointVector() << 3e5, 3e5, 3e5, 6e4, 6e4, 6e4).finished();
  auto robot = *stiffis::kinematics::find_ur_preset("ur5e");
  robot.set_joint_stiffness(truth);
  std::string csv =
      "id,q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,fx_n,fy_n,fz_n,mx_nm,my_nm,mz_nm,"
      "dx_mm,dy_mm,dz_mm\n";
  const double postures[3][6] = {{0.1, -1.2, 1.3, -0.4, 0.9, 2.6},
                                 {-2.0, -0.6, 2.0, 0.8, -1.1, 0.2},
                                 {1.0, -2.2, -1.4, 1.5, 1.7, -0.3}};
  const double forces[3][3] = {{10, -50, 20}, {-30, 5, 40}, {0, 0, -60}};
  for (int r = 0; r < 3; ++r) {
    stiffis::stiffness::Settings settings;
    settings.working_wrench << forces[r][0], forces[r][1], forces[r][2], 0, 0, 0;
    stiffis::stiffness::Model model;
    ASSERT_EQ(stiffis::stiffness::prepare_model(robot, settings, model).robot.error,
              stiffis::kinematics::ModelError::kNone);
    stiffis::stiffness::Workspace ws;
    stiffis::stiffness::Output o;
    JointVector q;
    for (int j = 0; j < 6; ++j) q(j) = postures[r][j];
    ASSERT_EQ(stiffis::stiffness::compute(model, ws, q, o), stiffis::stiffness::Status::kOk);
    char line[512];
    std::snprintf(line, sizeof line,
                  "r%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%g,%g,%g,,,,%.17g,%.17g,%.17g\n", r,
                  q(0), q(1), q(2), q(3), q(4), q(5), forces[r][0], forces[r][1], forces[r][2],
                  o.deflection(0) * 1e3, o.deflection(1) * 1e3, o.deflection(2) * 1e3);
    csv += line;
  }
  const std::string path = scratch("records.csv");
  write_file(path, csv);
  const Invocation run = stiffis("calibrate '" + path + "' --groups 1-3,4-6");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("non-negative linear least squares"), std::string::npos);
  const std::vector<double> k = joint_stiffness_line(run.out);
  ASSERT_EQ(k.size(), 6u);
  for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(k[j] / truth(static_cast<int>(j)), 1.0, 1e-9);
}

// The value after `key` on the report's line that starts with `line_start`.
double report_value(const std::string& report, const std::string& line_start,
                    const std::string& key) {
  for (const std::string& line : lines(report)) {
    if (line.rfind(line_start, 0) != 0) continue;
    const std::size_t at = line.find(key);
    if (at == std::string::npos) continue;
    return std::strtod(line.c_str() + at + key.size(), nullptr);
  }
  ADD_FAILURE() << "no '" << line_start << "..." << key << "' in:\n" << report;
  return 0;
}

TEST(CliCalibrate, LeaveOneOutReportsEachPostureAndTheRanking) {
  const Invocation run = stiffis(std::string("calibrate ") + STIFFIS_SOURCE_DIR +
                                 "/rules/calibration/ur5e_study_fea.csv --groups 1-3,4-6 "
                                 "--leave-one-out");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // A record's fold does not see it: its prediction error exceeds the in-sample residual.
  const double in_sample = report_value(run.out, "rms residual:", ": ");
  const double loo = report_value(run.out, "leave-one-out rms error:", ": ");
  EXPECT_GT(loo, in_sample);
  for (int r = 1; r <= 5; ++r) {
    EXPECT_NE(run.out.find("posture " + std::to_string(r)), std::string::npos);
  }
  EXPECT_NE(
      run.out.find("measured:      posture 4 > posture 5 > posture 3 > posture 2 > posture 1"),
      std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("measured ranking reproduced: fit no, leave-one-out no"),
            std::string::npos)
      << run.out;
}

TEST(CliCalibrate, FittedLinkLinesPastedIntoARobotFileGiveTheFitsDeflections) {
  const std::string study =
      std::string(STIFFIS_SOURCE_DIR) + "/rules/calibration/ur5e_study_fea.csv";
  const std::string shipped = std::string(STIFFIS_SOURCE_DIR) + "/rules/robots/ur5e_links.robot";
  const Invocation run =
      stiffis("calibrate " + study + " --robot-file " + shipped + " --groups none --links 2+3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  std::string link_lines;
  std::vector<double> model_mm;
  for (const std::string& line : lines(run.out)) {
    std::istringstream words(line);
    if (line.rfind("link ", 0) == 0 && line.find(" beam ") != std::string::npos) {
      link_lines += line + "\n";
    }
    if (line.find("x the robot file's compliance") != std::string::npos) {
      int link = 0, group = 0;
      double scale = 0;
      words >> link >> group >> scale;
      // The file is the fit (to its six digits): the multiplier of its own compliance is 1.
      EXPECT_NEAR(scale, 1.0, 1e-5) << line;
    }
    // Record rows: record, line, "posture", N, measured_mm, model_mm, ...
    int record = 0, file_line = 0, id_number = 0;
    std::string posture;
    double measured = 0, model = 0;
    if (words >> record >> file_line >> posture >> id_number >> measured >> model &&
        posture == "posture") {
      model_mm.push_back(model);
    }
  }
  ASSERT_EQ(model_mm.size(), 5u) << run.out;
  ASSERT_NE(link_lines.find("link 2 beam 0.42499999999999999 rigid"), std::string::npos) << run.out;
  // The shipped file with its link lines replaced by the printed ones.
  std::string pasted;
  for (const std::string& line : lines(read_all(shipped))) {
    if (line.rfind("link ", 0) == 0) continue;
    if (line == "end") pasted += link_lines;
    pasted += line + "\n";
  }
  const std::string path = scratch("fitted.robot");
  write_file(path, pasted);
  std::string postures = "q1,q2,q3,q4,q5,q6\n";
  for (const std::string& line : lines(read_all(study))) {
    const std::vector<std::string> f = split(line, ',');
    if (f[0] == "id") continue;
    postures += f[1] + "," + f[2] + "," + f[3] + "," + f[4] + "," + f[5] + "," + f[6] + "\n";
  }
  const Invocation kernel = stiffis("stiffness --robot-file '" + path + "' --degrees", postures);
  ASSERT_EQ(kernel.exit_code, 0) << kernel.err;
  const std::vector<std::string> rows = lines(kernel.out);
  ASSERT_EQ(rows.size(), 6u);
  const std::vector<std::string> header = split(rows[0], ',');
  const auto column = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "deflection_mm") - header.begin());
  ASSERT_LT(column, header.size());
  // The kernel with the pasted file against the fit's model |dp| (printed to 6 digits).
  for (std::size_t r = 0; r < 5; ++r) {
    EXPECT_NEAR(number(split(rows[r + 1], ',')[column]) / model_mm[r], 1.0, 1e-5) << r + 1;
  }
}

TEST(CliCalibrate, BadFilesNameLineAndColumn) {
  Invocation run = stiffis("calibrate - --degrees", "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,d_mm,temp\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("column 11 'temp': unknown column"), std::string::npos) << run.err;
  run = stiffis("calibrate - --degrees", "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,d_mm,d_m\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("give one unit only"), std::string::npos) << run.err;
  run = stiffis("calibrate - --degrees", "q1,q2,q3,q4,q5,q6,fx_n,fy_n,d_mm\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("fz_n"), std::string::npos) << run.err;
  run = stiffis("calibrate - --degrees",
                "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,d_mm\n0,-90,90,-90,-90,0,0,-50,0,0.04\n"
                "0,-90,90,-90,-90,0,0,-50,0,-0.04\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:3: column 10 'd_mm': a deflection magnitude cannot be negative"),
            std::string::npos)
      << run.err;
  run = stiffis("calibrate - --degrees",
                "q1,q2,q3,q4,q5,q6,fx_n,fy_n,fz_n,d_mm\n0,-90,90,-90,-90,0,0,-50,0,\n");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("stdin:2: no measurement"), std::string::npos) << run.err;
  run = stiffis("calibrate - --groups 1-3,3-6", "q1\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("joint listed twice (joint 3)"), std::string::npos) << run.err;
  run = stiffis("calibrate - --degrees",
                "q1_rad,q2_rad,q3_rad,q4_rad,q5_rad,q6_rad,fx_n,fy_n,fz_n,d_m\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(stiffis("calibrate").exit_code, 2);
  EXPECT_EQ(stiffis("calibrate x.csv --nope").exit_code, 2);
  run = stiffis("calibrate /nonexistent.csv");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("/nonexistent.csv"), std::string::npos);
  EXPECT_EQ(stiffis("calibrate --help").exit_code, 0);
  run = stiffis("calibrate - --links 2+2", "q1\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--links '2+2': link 2 listed twice"), std::string::npos) << run.err;
  run = stiffis("calibrate - --links 9", "q1\n");
  EXPECT_NE(run.err.find("--links '9': expected a link number 1..6"), std::string::npos) << run.err;
  run = stiffis("calibrate - --groups none", "q1\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("nothing to fit"), std::string::npos) << run.err;
}

}  // namespace
