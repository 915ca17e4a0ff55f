#pragma once
// Turning a parsed FirmwareConfig into the cycle's set-up: the robot (preset or robot file, with
// the joint stiffness override), the kernel settings (default load, surface normal), the
// assembler's protocol and defaults, the ADVICE search, and the rule bindings. Start-up only (may
// allocate). Errors name the config line of the key responsible, or the robot file's own FILE:LINE.

#include <cstdint>
#include <string>
#include <vector>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/node/advice.h>
#include <stiffis/node/sample_assembler.h>
#include "loop/config.h"
#include "loop/rule_loader.h"

namespace stiffis::firmware {

/// Everything derived from the config that the threads need (owned; lives as long as they do).
struct CycleSetup {
  cycle::Settings settings{};                ///< pipeline settings (robot, kernel, damping)
  node::AssemblerConfig assembler{};         ///< protocol IDs, default load/damping
  node::AdviceSetup advice{};                ///< the posture hint (advice.* keys)
  std::vector<cycle::Binding> bindings;      ///< views into the config's binding names
  std::vector<std::uint32_t> binding_lines;  ///< config line of each binding, for messages
  std::string robot_description;             ///< "preset ur5e" or "robot file PATH", for logs
};

/// Build `out` from `config` (which must outlive `out`: bindings view its strings). False with
/// a one-line `FILE:LINE: error: ...` in `error` when the robot or a setting is refused (also a
/// `cpu` this process cannot run on: the config parser does not know the machine).
[[nodiscard]] bool build_cycle_setup(const FirmwareConfig& config, CycleSetup& out,
                                     std::string& error);

/// The bindings and stability output of `setup` for load_rule_set().
[[nodiscard]] RuleBindings rule_bindings(const FirmwareConfig& config, const CycleSetup& setup);

}  // namespace stiffis::firmware
