#include "loop/setup.h"

#include <sched.h>

#include <array>
#include <numbers>

#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_presets.h>
#include "hostio/read_file.h"

namespace stiffis::firmware {
namespace {

bool load_robot(const FirmwareConfig& config, kinematics::RobotModel& robot, std::string& error,
                std::string& description) {
  if (config.robot_file.empty()) {
    const kinematics::RobotModel* preset = kinematics::find_ur_preset(config.robot_model);
    if (preset == nullptr) {
      error.assign(config.where("robot_model"))
          .append(": error: unknown robot_model '")
          .append(config.robot_model)
          .append("': expected one of ")
          .append(kinematics::ur_preset_names());
      return false;
    }
    robot = *preset;
    description.assign("preset ").append(config.robot_model);
    return true;
  }
  std::string text;
  std::string reason;
  if (!hostio::read_file(config.robot_file, hostio::kRobotFileLimit, text, reason)) {
    error.assign(config.where("robot_file"))
        .append(": error: cannot read robot file '")
        .append(config.robot_file)
        .append("': ")
        .append(reason);
    return false;
  }
  kinematics::RobotFileError file_error;
  if (!kinematics::parse_robot_file(text, robot, file_error)) {
    std::array<char, 512> buffer{};
    kinematics::format_robot_file_error(file_error, config.robot_file, buffer.data(),
                                        buffer.size());
    error.assign(buffer.data());
    return false;
  }
  description.assign("robot file ").append(config.robot_file);
  return true;
}

// A CPU the process may not run on is otherwise found only when the real-time threads start:
// pthread_setaffinity_np() fails and they run unpinned with a warning. That is a config
// mistake, so it is refused here, where --check sees it, naming the config line.
bool check_cpu(const FirmwareConfig& config, std::string& error) {
  if (config.cpu < 0) return true;
  cpu_set_t allowed;
  CPU_ZERO(&allowed);
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return true;  // cannot tell: let run
  if (config.cpu < CPU_SETSIZE && CPU_ISSET(static_cast<std::size_t>(config.cpu), &allowed)) {
    return true;
  }
  std::string list;
  for (int c = 0; c < CPU_SETSIZE; ++c) {
    if (!CPU_ISSET(static_cast<std::size_t>(c), &allowed)) continue;
    if (!list.empty()) list.append(" ");
    list.append(std::to_string(c));
  }
  error.assign(config.where("cpu"))
      .append(": error: cpu ")
      .append(std::to_string(config.cpu))
      .append(" is not available to this process (available: ")
      .append(list)
      .append(")");
  return false;
}

planner::Objective objective_of(cycle::Quantity quantity) {
  switch (quantity) {
    case cycle::Quantity::kNormalStiffness:
      return planner::Objective::kNormalStiffness;
    case cycle::Quantity::kMinStiffness:
      return planner::Objective::kMinTranslationalStiffness;
    default:  // the parser admits only these three
      return planner::Objective::kWorkingStiffness;
  }
}

node::AdviceSetup advice_setup(const AdviceConfig& config) {
  node::AdviceSetup advice;
  advice.enabled = config.enabled;
  advice.every_n_cycles = config.every_n_cycles;
  advice.search.samples = config.samples;
  advice.search.range_rad = config.range_deg * (std::numbers::pi / 180.0);
  advice.search.objective = objective_of(config.objective);
  return advice;
}

}  // namespace

bool build_cycle_setup(const FirmwareConfig& config, CycleSetup& out, std::string& error) {
  if (!check_cpu(config, error)) return false;
  cycle::Settings settings;
  if (!load_robot(config, settings.robot, error, out.robot_description)) return false;
  if (config.joint_stiffness_nm_per_rad) {
    kinematics::JointVector k;
    for (int j = 0; j < 6; ++j)
      k[j] = (*config.joint_stiffness_nm_per_rad)[static_cast<std::size_t>(j)];
    settings.robot.set_joint_stiffness(k);
  }
  settings.kernel.working_wrench.setZero();
  settings.kernel.working_wrench.head<3>() = kinematics::Vector3(
      config.working_load_n[0], config.working_load_n[1], config.working_load_n[2]);
  settings.kernel.surface_normal = kinematics::Vector3(
      config.surface_normal[0], config.surface_normal[1], config.surface_normal[2]);
  settings.default_damping_ratio = config.damping_ratio;

  cycle::Model probe;
  const cycle::SetupError setup_error = cycle::prepare(settings, probe);
  if (setup_error != cycle::SetupError::kNone) {
    const bool normal = probe.settings_error == stiffness::SettingsError::kZeroNormal;
    const char* key = setup_error == cycle::SetupError::kRobotInvalid
                          ? (config.joint_stiffness_nm_per_rad ? "joint_stiffness_nm_per_rad"
                             : config.robot_file.empty()       ? "robot_model"
                                                               : "robot_file")
                      : normal ? "surface_normal"
                               : "working_load_n";
    error.assign(config.where(key)).append(": error: ").append(cycle::to_string(setup_error));
    if (setup_error == cycle::SetupError::kSettingsInvalid) {
      error.append(": ").append(stiffness::to_string(probe.settings_error));
    }
    if (setup_error == cycle::SetupError::kRobotInvalid) {
      error.append(": ").append(kinematics::to_string(probe.robot_check.error));
      if (probe.robot_check.joint != 0) {
        error.append(" (joint ").append(std::to_string(probe.robot_check.joint)).append(")");
      }
    }
    return false;
  }

  node::AssemblerConfig assembler;
  assembler.protocol.input_base_id = config.input_base_id;
  assembler.protocol.output_base_id = config.output_base_id;
  const canproto::ConfigStatus protocol_status = canproto::validate(assembler.protocol);
  if (protocol_status != canproto::ConfigStatus::kOk) {
    error.assign(config.where("output_base_id"))
        .append(": error: ")
        .append(canproto::to_string(protocol_status));
    return false;
  }
  assembler.default_force_n = config.working_load_n;
  assembler.default_damping_ratio = config.damping_ratio;
  assembler.max_sample_span_ns = static_cast<std::int64_t>(config.sample_span_us) * 1000;

  out.settings = settings;
  out.assembler = assembler;
  out.advice = advice_setup(config.advice);
  out.bindings.clear();
  out.binding_lines.clear();
  for (const ConfiguredBinding& b : config.bindings) {
    out.bindings.push_back({b.input_name, b.quantity});
    out.binding_lines.push_back(b.line);
  }
  return true;
}

RuleBindings rule_bindings(const FirmwareConfig& config, const CycleSetup& setup) {
  std::uint32_t stability_line = 0;
  for (const auto& [key, line] : config.set_keys) {
    if (key == "stability_output") stability_line = line;
  }
  return RuleBindings{setup.bindings, config.stability_output, config.source_file,
                      setup.binding_lines, stability_line};
}

}  // namespace stiffis::firmware
