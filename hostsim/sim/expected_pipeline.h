#pragma once
// The simulator's own copy of the firmware's pipeline, set up from the same config file: the
// robot model, kernel settings, rule file and bindings, protocol IDs and assembler defaults. The
// simulator runs it over exactly the samples the firmware must have seen (after quantization on
// the wire) and expects bit-identical RESULT/INDICES frames back.

#include <memory>
#include <string>

#include <stiffis/canproto/protocol.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/node/sample_assembler.h>
#include "loop/config.h"
#include "loop/setup.h"

namespace stiffis::hostsim {

/// Not movable once set up: `setup.bindings` view strings inside `config`.
struct ExpectedPipeline {
  firmware::FirmwareConfig config;        ///< the parsed firmware config
  firmware::CycleSetup setup;             ///< built by the firmware's own set-up code
  node::AssemblerConfig assembler{};      ///< IDs, defaults (as the firmware's assembler)
  cycle::Model model{};                   ///< robot + kernel settings
  std::unique_ptr<cycle::RuleSet> rules;  ///< the rule file, bound (large: on the heap)
};

/// Loads `config_path` and sets everything up with the firmware's own start-up functions
/// (firmware::build_cycle_setup, firmware::load_rule_set), so the two cannot drift apart. False
/// with `error` ("FILE:LINE: ..." where the config or rule file is at fault).
bool setup_expected_pipeline(const std::string& config_path, ExpectedPipeline& out,
                             std::string& error);

}  // namespace stiffis::hostsim
