// stiffis-hostsim: plays the robot on a CAN bus and checks every answer of the firmware.
#include <cstdio>
#include <string>

#include "sim/expected_pipeline.h"
#include "sim/options.h"
#include "sim/simulator.h"

int main(int argc, char** argv) {
  using namespace stiffis::hostsim;
  std::string error;
  bool help = false;
  const auto options = parse_options(argc, argv, error, help);
  if (help) {
    std::fputs(usage_text(), stdout);
    return kExitOk;
  }
  if (!options) {
    std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
    return kExitSetup;
  }
  ExpectedPipeline pipeline;
  if (!setup_expected_pipeline(options->config_path, pipeline, error)) {
    std::fprintf(stderr, "stiffis-hostsim: %s\n", error.c_str());
    return kExitSetup;
  }
  return run_simulation(*options, pipeline);
}
