#include "sim/expected_pipeline.h"

#include "loop/rule_loader.h"

namespace stiffis::hostsim {

bool setup_expected_pipeline(const std::string& config_path, ExpectedPipeline& out,
                             std::string& error) {
  auto loaded = firmware::load_config(config_path);
  if (!loaded.config) {
    error = loaded.error;
    return false;
  }
  out.config = std::move(*loaded.config);
  if (!firmware::build_cycle_setup(out.config, out.setup, error)) return false;
  out.assembler = out.setup.assembler;
  const auto setup = cycle::prepare(out.setup.settings, out.model);
  if (setup != cycle::SetupError::kNone) {
    error = out.config.source_file + ": error: " + cycle::to_string(setup);
    return false;
  }
  out.rules = std::make_unique<cycle::RuleSet>();
  if (!firmware::load_rule_set(out.config.rule_file, firmware::rule_bindings(out.config, out.setup),
                               *out.rules, error)) {
    return false;
  }
  out.rules->generation = 1;
  return true;
}

}  // namespace stiffis::hostsim
