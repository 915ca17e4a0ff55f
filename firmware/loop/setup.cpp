#include "loop/setup.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "kinematics/robot_file.h"
#include "kinematics/ur_presets.h"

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
  std::ifstream in(config.robot_file, std::ios::binary);
  if (!in) {
    error.assign(config.where("robot_file"))
        .append(": error: cannot read robot file '")
        .append(config.robot_file)
        .append("': ")
        .append(std::strerror(errno));
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  kinematics::RobotFileError file_error;
  if (!kinematics::parse_robot_file(text.str(), robot, file_error)) {
    std::array<char, 512> buffer{};
    kinematics::format_robot_file_error(file_error, config.robot_file, buffer.data(),
                                        buffer.size());
    error.assign(buffer.data());
    return false;
  }
  description.assign("robot file ").append(config.robot_file);
  return true;
}

}  // namespace

bool build_cycle_setup(const FirmwareConfig& config, CycleSetup& out, std::string& error) {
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
    const char* key = setup_error == cycle::SetupError::kRobotInvalid
                          ? (config.joint_stiffness_nm_per_rad ? "joint_stiffness_nm_per_rad"
                             : config.robot_file.empty()       ? "robot_model"
                                                               : "robot_file")
                          : "working_load_n";
    error.assign(config.where(key)).append(": error: ").append(cycle::to_string(setup_error));
    if (setup_error == cycle::SetupError::kRobotInvalid) {
      error.append(": ").append(kinematics::to_string(probe.robot_check.error));
      if (probe.robot_check.joint != 0) {
        error.append(" (joint ").append(std::to_string(probe.robot_check.joint)).append(")");
      }
    }
    return false;
  }

  canproto::AssemblerConfig assembler;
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
  out.bindings.clear();
  for (const ConfiguredBinding& b : config.bindings) {
    out.bindings.push_back({b.input_name, b.quantity});
  }
  return true;
}

RuleBindings rule_bindings(const FirmwareConfig& config, const CycleSetup& setup) {
  return RuleBindings{setup.bindings, config.stability_output};
}

}  // namespace stiffis::firmware
