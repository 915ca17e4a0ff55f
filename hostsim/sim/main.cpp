// stiffis-hostsim: plays the robot on a CAN bus and checks every answer of the firmware.
#include <cstdio>
#include <string>

#include "hostio/standard_output.h"
#include "sim/expected_pipeline.h"
#include "sim/options.h"
#include "sim/simulator.h"

namespace {

int run(int argc, char** argv) {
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

}  // namespace

// The summary on stdout is what tests and scripts read: output that did not reach it is a
// failure (exit 1 with the reason), as in every other program.
int main(int argc, char** argv) {
  stiffis::hostio::guard_standard_streams();
  return stiffis::hostio::finish_standard_output("stiffis-hostsim", run(argc, argv));
}
