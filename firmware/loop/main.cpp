// `stiffis-firmware --config FILE`: the real-time stiffness/stability loop on SocketCAN.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hostio/standard_output.h"
#include "loop/config.h"
#include "loop/firmware.h"

namespace {

void print_usage(std::FILE* to) {
  std::fprintf(
      to,
      "usage: stiffis-firmware --config FILE [--check] [--summary FILE] "
      "[--run-for-ms N]\n\n"
      "  --config FILE     configuration (see firmware/stiffis.conf)\n"
      "  --check           validate config, robot and rule file, print one line, exit\n"
      "  --summary FILE    also write the end-of-run summary to FILE\n"
      "  --run-for-ms N    stop by itself after N ms (tests, demos)\n\n"
      "signals: SIGHUP reloads the rule file; SIGUSR1 prints the summary and keeps running;\n"
      "SIGINT/SIGTERM stop with a summary.\n\n"
      "config keys:\n%s",
      stiffis::firmware::config_key_summary());
}

}  // namespace

namespace hostio = stiffis::hostio;
constexpr const char* kProgram = "stiffis-firmware";

int main(int argc, char** argv) {
  hostio::guard_standard_streams();
  stiffis::firmware::FirmwareOptions options;
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(arg, "--help") == 0 || std::strcmp(arg, "-h") == 0) {
      print_usage(stdout);
      return hostio::finish_standard_output(kProgram, 0);
    }
    if (std::strcmp(arg, "--check") == 0) {
      options.check_only = true;
    } else if (std::strcmp(arg, "--config") == 0 && has_value) {
      options.config_path = argv[++i];
    } else if (std::strcmp(arg, "--summary") == 0 && has_value) {
      options.summary_path = argv[++i];
    } else if (std::strcmp(arg, "--run-for-ms") == 0 && has_value) {
      char* end = nullptr;
      const long long ms = std::strtoll(argv[++i], &end, 10);
      if (end == argv[i] || *end != '\0' || ms <= 0) {
        std::fprintf(stderr, "stiffis-firmware: --run-for-ms needs a positive integer, got '%s'\n",
                     argv[i]);
        return 2;
      }
      options.run_for_ms = ms;
    } else {
      std::fprintf(stderr, "stiffis-firmware: unknown or incomplete argument '%s'\n\n", arg);
      print_usage(stderr);
      return 2;
    }
  }
  if (options.config_path.empty()) {
    std::fprintf(stderr, "stiffis-firmware: --config FILE is required\n\n");
    print_usage(stderr);
    return 2;
  }
  return hostio::finish_standard_output(kProgram, stiffis::firmware::run_firmware(options));
}
