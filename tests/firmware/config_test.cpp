// The firmware config parser: the shipped file parses to the documented defaults, every key is
// read, and every error is reported with its exact FILE:LINE message.
#include "loop/config.h"

#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <ostream>
#include <string>

#include "allocation_counter.h"

namespace stiffis::firmware {
namespace {

const std::string kFile = "test.conf";

FirmwareConfig parse_ok(const std::string& text) {
  const ConfigResult result = parse_config(text, kFile);
  EXPECT_TRUE(result.config.has_value()) << result.error;
  return result.config.value_or(FirmwareConfig{});
}

std::string parse_error(const std::string& text) {
  const ConfigResult result = parse_config(text, kFile);
  EXPECT_FALSE(result.config.has_value());
  return result.error;
}

TEST(FirmwareConfig, ShippedFileParsesToTheDocumentedDefaults) {
  const std::string path = std::string(STIFFIS_SOURCE_DIR) + "/firmware/stiffis.conf";
  const ConfigResult result = load_config(path);
  ASSERT_TRUE(result.config.has_value()) << result.error;
  const FirmwareConfig& c = *result.config;
  EXPECT_EQ(c.can_interface, "vcan0");
  EXPECT_EQ(c.input_base_id, 0x110);
  EXPECT_EQ(c.output_base_id, 0x190);
  EXPECT_EQ(c.can_receive_buffer_bytes, 1048576u);
  EXPECT_EQ(c.robot_model, "ur5e");
  EXPECT_TRUE(c.robot_file.empty());
  EXPECT_FALSE(c.joint_stiffness_nm_per_rad.has_value());
  const auto expected_rules =
      std::filesystem::path(STIFFIS_SOURCE_DIR) / "rules/ur5e_stability.fcl";
  EXPECT_EQ(std::filesystem::path(c.rule_file), expected_rules.lexically_normal());
  EXPECT_EQ(c.working_load_n, (std::array<double, 3>{0.0, -50.0, 0.0}));
  EXPECT_DOUBLE_EQ(c.damping_ratio, 0.05);
  EXPECT_EQ(c.surface_normal, (std::array<double, 3>{0.0, 1.0, 0.0}));
  EXPECT_EQ(c.supervision_period_us, 2000u);
  EXPECT_EQ(c.stale_timeout_us, 10000u);
  EXPECT_EQ(c.sample_span_us, 1000u);
  EXPECT_EQ(c.deadline_us, 1000u);
  EXPECT_EQ(c.cpu, -1);
  EXPECT_EQ(c.priority, 80);
  EXPECT_EQ(c.stability_output, "stability");
  ASSERT_EQ(c.bindings.size(), 3u);
  EXPECT_EQ(c.bindings[0].input_name, "stiffness");
  EXPECT_EQ(c.bindings[0].quantity, cycle::Quantity::kWorkingStiffness);
  EXPECT_EQ(c.bindings[1].input_name, "deformation");
  EXPECT_EQ(c.bindings[1].quantity, cycle::Quantity::kDeformation);
  EXPECT_EQ(c.bindings[2].input_name, "damping");
  EXPECT_EQ(c.bindings[2].quantity, cycle::Quantity::kDamping);
  EXPECT_GT(c.bindings[0].line, 0u);
  EXPECT_FALSE(c.advice.enabled);  // off: the shipped answers stay RESULT, INDICES, STATUS
  EXPECT_EQ(c.advice.samples, 36u);
  EXPECT_EQ(c.advice.every_n_cycles, 1u);
  EXPECT_EQ(c.advice.objective, cycle::Quantity::kWorkingStiffness);
  EXPECT_DOUBLE_EQ(c.advice.range_deg, 360.0);
}

TEST(FirmwareConfig, TheShippedAdviceKeysAreTheBuiltInDefaults) {
  const FirmwareConfig shipped =
      *load_config(std::string(STIFFIS_SOURCE_DIR) + "/firmware/stiffis.conf").config;
  const FirmwareConfig built_in = parse_ok("rule_file = a.fcl\n");
  EXPECT_EQ(shipped.advice.enabled, built_in.advice.enabled);
  EXPECT_EQ(shipped.advice.samples, built_in.advice.samples);
  EXPECT_EQ(shipped.advice.every_n_cycles, built_in.advice.every_n_cycles);
  EXPECT_EQ(shipped.advice.objective, built_in.advice.objective);
  EXPECT_EQ(shipped.advice.range_deg, built_in.advice.range_deg);
}

TEST(FirmwareConfig, EveryAdviceKeyIsRead) {
  const FirmwareConfig c = parse_ok(
      "rule_file = a.fcl\n"
      "advice.enabled = true\n"
      "advice.samples = 720\n"
      "advice.every_n_cycles = 5\n"
      "advice.objective = min_stiffness\n"
      "advice.range_deg = 90.5\n");
  EXPECT_TRUE(c.advice.enabled);
  EXPECT_EQ(c.advice.samples, 720u);
  EXPECT_EQ(c.advice.every_n_cycles, 5u);
  EXPECT_EQ(c.advice.objective, cycle::Quantity::kMinStiffness);
  EXPECT_DOUBLE_EQ(c.advice.range_deg, 90.5);
  EXPECT_EQ(parse_ok("rule_file = a.fcl\nadvice.objective = normal_stiffness\n").advice.objective,
            cycle::Quantity::kNormalStiffness);
  EXPECT_FALSE(parse_ok("rule_file = a.fcl\nadvice.enabled = false\n").advice.enabled);
}

TEST(FirmwareConfig, DefaultsApplyWithOnlyTheRuleFile) {
  const FirmwareConfig c = parse_ok("rule_file = /abs/rules.fcl\n");
  EXPECT_EQ(c.rule_file, "/abs/rules.fcl");
  EXPECT_EQ(c.can_interface, "vcan0");
  EXPECT_EQ(c.supervision_period_us, 2000u);
  EXPECT_EQ(c.priority, 80);
  ASSERT_EQ(c.bindings.size(), 3u);
  EXPECT_EQ(c.bindings[2].line, 0u);  // built-in default binding
  EXPECT_EQ(c.where("rule_file"), "test.conf:1");
  EXPECT_EQ(c.where("priority"), "test.conf");
}

TEST(FirmwareConfig, EveryKeyIsRead) {
  const FirmwareConfig c = parse_ok(
      "# comment line\n"
      "\n"
      "   can_interface   =   can1   # trailing comment\n"
      "input_base_id = 0x200\n"
      "output_base_id = 768\n"
      "can_receive_buffer_bytes = 0\n"
      "robot_file = arms/my.robot\n"
      "joint_stiffness_nm_per_rad = 1e5, 2e5, 3e5, 4e5, 5e5, 6e5\n"
      "rule_file = r/x.fis\r\n"
      "working_load_n = 10 0 -20\n"
      "damping_ratio = 0.03\n"
      "surface_normal = 0 0 2\n"
      "stale_timeout_us = 5000\n"
      "supervision_period_us = 1000\n"
      "deadline_us = 500\n"
      "cpu = 1\n"
      "priority = 0\n"
      "stability_output = score\n"
      "input.k = normal_stiffness\n"
      "input.Cond = condition_number\n"
      "sample_span_us = 2700\n");
  EXPECT_EQ(c.can_interface, "can1");
  EXPECT_EQ(c.input_base_id, 0x200);
  EXPECT_EQ(c.output_base_id, 768);
  EXPECT_EQ(c.can_receive_buffer_bytes, 0u);
  EXPECT_EQ(c.robot_file, "arms/my.robot");  // relative to the config's directory (".")
  ASSERT_TRUE(c.joint_stiffness_nm_per_rad.has_value());
  EXPECT_EQ(*c.joint_stiffness_nm_per_rad, (std::array<double, 6>{1e5, 2e5, 3e5, 4e5, 5e5, 6e5}));
  EXPECT_EQ(c.rule_file, "r/x.fis");
  EXPECT_EQ(c.working_load_n, (std::array<double, 3>{10.0, 0.0, -20.0}));
  EXPECT_DOUBLE_EQ(c.damping_ratio, 0.03);
  EXPECT_EQ(c.surface_normal, (std::array<double, 3>{0.0, 0.0, 1.0}));  // normalised
  EXPECT_EQ(c.stale_timeout_us, 5000u);
  EXPECT_EQ(c.sample_span_us, 2700u);
  EXPECT_EQ(c.supervision_period_us, 1000u);
  EXPECT_EQ(c.deadline_us, 500u);
  EXPECT_EQ(c.cpu, 1);
  EXPECT_EQ(c.priority, 0);
  EXPECT_EQ(c.stability_output, "score");
  ASSERT_EQ(c.bindings.size(), 2u);  // explicit bindings replace the defaults
  EXPECT_EQ(c.bindings[0].input_name, "k");
  EXPECT_EQ(c.bindings[0].quantity, cycle::Quantity::kNormalStiffness);
  EXPECT_EQ(c.bindings[0].line, 19u);
  EXPECT_EQ(c.bindings[1].input_name, "Cond");
  EXPECT_EQ(c.bindings[1].quantity, cycle::Quantity::kConditionNumber);
  EXPECT_EQ(c.where("cpu"), "test.conf:16");
}

TEST(FirmwareConfig, RelativePathsAreResolvedAgainstTheConfigDirectory) {
  const ConfigResult result = parse_config("rule_file = ../rules/a.fcl\n", "/etc/stiffis/x.conf");
  ASSERT_TRUE(result.config.has_value()) << result.error;
  EXPECT_EQ(result.config->rule_file, "/etc/rules/a.fcl");
}

TEST(FirmwareConfig, UnreadableFileIsAnErrorNamingIt) {
  const ConfigResult result = load_config("/nonexistent/stiffis.conf");
  ASSERT_FALSE(result.config.has_value());
  EXPECT_EQ(result.error,
            "/nonexistent/stiffis.conf: error: cannot read config file: No such file or "
            "directory");
}

TEST(FirmwareConfig, ADirectoryIsNotReadAsAnEmptyConfig) {
  const ConfigResult result = load_config(STIFFIS_SOURCE_DIR);
  ASSERT_FALSE(result.config.has_value());
  EXPECT_EQ(result.error,
            std::string(STIFFIS_SOURCE_DIR) + ": error: cannot read config file: is a directory");
}

TEST(FirmwareConfig, AUtf8ByteOrderMarkIsSkipped) {
  // Windows editors write one; it used to become part of the first key ("unknown key").
  const FirmwareConfig c = parse_ok("\xEF\xBB\xBFrule_file = a.fcl\ncpu = 0\n");
  EXPECT_EQ(c.rule_file, "a.fcl");
  EXPECT_EQ(c.cpu, 0);
  // Only at the start of the file: elsewhere it stays an error naming the line.
  EXPECT_EQ(parse_error("rule_file = a.fcl\n\xEF\xBB\xBF\n"),
            "test.conf:2: error: expected 'key = value', got '\xEF\xBB\xBF'");
}

struct ErrorCase {
  const char* text;
  const char* message;
};

class FirmwareConfigError : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(FirmwareConfigError, IsReportedWithItsExactLine) {
  EXPECT_EQ(parse_error(GetParam().text), GetParam().message);
}

const ErrorCase kErrorCases[] = {
    {"rule_file = a.fcl\nbogus = 1\n",
     "test.conf:2: error: unknown key 'bogus' (valid keys: see firmware/stiffis.conf)"},
    {"rule_file = a.fcl\n\njust words\n",
     "test.conf:3: error: expected 'key = value', got 'just words'"},
    {"rule_file = a.fcl\n = 3\n", "test.conf:2: error: missing key before '='"},
    {"rule_file =   # nothing\n", "test.conf:1: error: missing value for 'rule_file'"},
    {"rule_file = a.fcl\npriority = 10\npriority = 20\n",
     "test.conf:3: error: 'priority' is set twice (first on line 2)"},
    {"rule_file = a.fcl\ncan_interface = a_very_long_name0\n",
     "test.conf:2: error: invalid value 'a_very_long_name0' for 'can_interface': expected an "
     "interface name of 1..15 characters without spaces, '/' or ':' (e.g. can0, vcan0)"},
    {"rule_file = a.fcl\ninput_base_id = 0x7FC\n",
     "test.conf:2: error: invalid value '0x7FC' for 'input_base_id': expected an 11-bit CAN ID "
     "0x000..0x7FB (the 5 input IDs start here)"},
    {"rule_file = a.fcl\noutput_base_id = -1\n",
     "test.conf:2: error: invalid value '-1' for 'output_base_id': expected an 11-bit CAN ID "
     "0x000..0x7FC (the 4 output IDs start here)"},
    {"rule_file = a.fcl\ncan_receive_buffer_bytes = 1e6\n",
     "test.conf:2: error: invalid value '1e6' for 'can_receive_buffer_bytes': expected bytes "
     "0..268435456 (0 = the kernel's default)"},
    {"rule_file = a.fcl\ninput_base_id = 0x18E\n",
     "test.conf:2: error: input IDs 0x18E..0x192 and output IDs 0x190..0x193 overlap"},
    {"rule_file = a.fcl\noutput_base_id = 0x10D\n",  // only ADVICE (0x110) on JOINTS_12
     "test.conf:2: error: input IDs 0x110..0x114 and output IDs 0x10D..0x110 overlap"},
    {"rule_file = a.fcl\nrobot_model = ur5e!\n",
     "test.conf:2: error: invalid value 'ur5e!' for 'robot_model': expected a preset name such "
     "as ur5e"},
    {"robot_model = ur5\nrule_file = a.fcl\nrobot_file = x.robot\n",
     "test.conf:3: error: 'robot_model' (line 1) and 'robot_file' exclude each other: give one"},
    {"rule_file = a.fcl\njoint_stiffness_nm_per_rad = 1 2 3 4 5\n",
     "test.conf:2: error: invalid value '1 2 3 4 5' for 'joint_stiffness_nm_per_rad': expected 6 "
     "positive numbers (N m/rad) separated by spaces or commas"},
    {"rule_file = a.fcl\njoint_stiffness_nm_per_rad = 1 2 3 4 5 0\n",
     "test.conf:2: error: invalid value '1 2 3 4 5 0' for 'joint_stiffness_nm_per_rad': expected "
     "6 positive numbers (N m/rad) separated by spaces or commas"},
    {"rule_file = a.fcl\nworking_load_n = 0 -50 x\n",
     "test.conf:2: error: invalid value '0 -50 x' for 'working_load_n': expected 3 numbers (Fx Fy "
     "Fz in N, base frame) separated by spaces or commas"},
    {"rule_file = a.fcl\nworking_load_n = 0 0 0\n",
     "test.conf:2: error: invalid value '0 0 0' for 'working_load_n': expected a non-zero force "
     "(the working stiffness is |F| / |dp|)"},
    {"rule_file = a.fcl\ndamping_ratio = 0.7\n",
     "test.conf:2: error: invalid value '0.7' for 'damping_ratio': expected a damping ratio "
     "0..0.65535 (the PROCESS frame's range)"},
    {"rule_file = a.fcl\ndamping_ratio = nan\n",
     "test.conf:2: error: invalid value 'nan' for 'damping_ratio': expected a damping ratio "
     "0..0.65535 (the PROCESS frame's range)"},
    {"rule_file = a.fcl\nsurface_normal = 0 0 0\n",
     "test.conf:2: error: invalid value '0 0 0' for 'surface_normal': expected a non-zero vector "
     "(it is normalised)"},
    {"rule_file = a.fcl\nstale_timeout_us = 10ms\n",
     "test.conf:2: error: invalid value '10ms' for 'stale_timeout_us': expected microseconds "
     "100..60000000"},
    {"rule_file = a.fcl\nsample_span_us = 5\n",
     "test.conf:2: error: invalid value '5' for 'sample_span_us': expected microseconds "
     "10..1000000"},
    {"rule_file = a.fcl\nsupervision_period_us = 50\n",
     "test.conf:2: error: invalid value '50' for 'supervision_period_us': expected microseconds "
     "100..1000000"},
    {"rule_file = a.fcl\ndeadline_us = 0\n",
     "test.conf:2: error: invalid value '0' for 'deadline_us': expected microseconds 1..1000000"},
    {"rule_file = a.fcl\ndeadline_us = 3000\n",
     "test.conf:2: error: 'deadline_us' (3000) exceeds 'supervision_period_us' (2000)"},
    {"rule_file = a.fcl\nstale_timeout_us = 1000\n",
     "test.conf:2: error: 'stale_timeout_us' (1000) is below 'supervision_period_us' (2000): "
     "staleness is checked once a period"},
    {"rule_file = a.fcl\nstale_timeout_us = 3000\nsupervision_period_us = 4000\n",
     "test.conf:3: error: 'stale_timeout_us' (3000) is below 'supervision_period_us' (4000): "
     "staleness is checked once a period"},
    {"rule_file = a.fcl\ncpu = first\n",
     "test.conf:2: error: invalid value 'first' for 'cpu': expected 'any' or a CPU number "
     "0..1023"},
    {"rule_file = a.fcl\npriority = 100\n",
     "test.conf:2: error: invalid value '100' for 'priority': expected a SCHED_FIFO priority "
     "1..99, or 0 for normal scheduling"},
    {"rule_file = a.fcl\npriority = +5\n",
     "test.conf:2: error: invalid value '+5' for 'priority': expected a SCHED_FIFO priority "
     "1..99, or 0 for normal scheduling"},
    {"rule_file = a.fcl\nstability_output = 2x\n",
     "test.conf:2: error: invalid value '2x' for 'stability_output': expected an output variable "
     "name"},
    {"rule_file = a.fcl\ninput.stiffness = stiffness\n",
     "test.conf:2: error: invalid value 'stiffness' for 'input.stiffness': expected one of "
     "working_stiffness, deformation, damping, directional_stiffness, normal_stiffness, "
     "min_stiffness, max_stiffness, condition_number, manipulability"},
    {"rule_file = a.fcl\ninput. = damping\n",
     "test.conf:2: error: invalid key 'input.': expected 'input.NAME' with NAME a fuzzy input "
     "variable name"},
    {"rule_file = a.fcl\ninput.a = damping\ninput.b = deformation\ninput.a = damping\n",
     "test.conf:4: error: 'input.a' is set twice (first on line 2)"},
    {"priority = 1\n", "test.conf: error: required key 'rule_file' is missing"},
    {"rule_file = a.fcl\nadvice.enabled = yes\n",
     "test.conf:2: error: invalid value 'yes' for 'advice.enabled': expected true or false"},
    {"rule_file = a.fcl\nadvice.samples = 0\n",
     "test.conf:2: error: invalid value '0' for 'advice.samples': expected a count of rotations "
     "1..720"},
    {"rule_file = a.fcl\n\nadvice.samples = 721\n",
     "test.conf:3: error: invalid value '721' for 'advice.samples': expected a count of rotations "
     "1..720"},
    {"rule_file = a.fcl\nadvice.every_n_cycles = 0\n",
     "test.conf:2: error: invalid value '0' for 'advice.every_n_cycles': expected a count of "
     "published samples 1..1000000 (1 = every sample)"},
    {"rule_file = a.fcl\nadvice.objective = stability\n",
     "test.conf:2: error: invalid value 'stability' for 'advice.objective': expected "
     "working_stiffness, normal_stiffness or min_stiffness (the stiffness objectives the search "
     "ranks in the loop)"},
    {"rule_file = a.fcl\nadvice.objective = deformation\n",
     "test.conf:2: error: invalid value 'deformation' for 'advice.objective': expected "
     "working_stiffness, normal_stiffness or min_stiffness (the stiffness objectives the search "
     "ranks in the loop)"},
    {"rule_file = a.fcl\nadvice.range_deg = 0\n",
     "test.conf:2: error: invalid value '0' for 'advice.range_deg': expected degrees in (0, 360], "
     "the span centred on the current rotation"},
    {"rule_file = a.fcl\nadvice.range_deg = 360.5\n",
     "test.conf:2: error: invalid value '360.5' for 'advice.range_deg': expected degrees in (0, "
     "360], the span centred on the current rotation"},
    {"rule_file = a.fcl\nadvice.range_deg = nan\n",
     "test.conf:2: error: invalid value 'nan' for 'advice.range_deg': expected degrees in (0, "
     "360], the span centred on the current rotation"},
    {"rule_file = a.fcl\nadvice.enable = true\n",
     "test.conf:2: error: unknown key 'advice.enable' (the advice keys are advice.enabled, "
     "advice.samples, advice.every_n_cycles, advice.objective, advice.range_deg)"},
};

// Stable, readable CTest names (by default gtest prints the struct's bytes, i.e. pointers):
// the message after "error: ", cut, with everything but letters and digits as '_'.
void PrintTo(const ErrorCase& c, std::ostream* out) {
  std::string name = c.message;
  const auto at = name.find("error: ");
  name = name.substr(at == std::string::npos ? 0 : at + 7, 48);
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  *out << name;
}

INSTANTIATE_TEST_SUITE_P(EachError, FirmwareConfigError, ::testing::ValuesIn(kErrorCases));

}  // namespace
}  // namespace stiffis::firmware
