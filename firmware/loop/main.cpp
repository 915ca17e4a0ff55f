// `stiffis-firmware --config FILE`: the real-time stiffness/stability loop on SocketCAN.
#include <cstdint>
#include <cstdio>
#include <string>

#include "hostio/command_line.h"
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

// Spelled as in print_usage(). A repeated option takes its last value, as it always has.
constexpr hostio::OptionSpec kOptions[] = {
    {"config", "FILE", true},
    {"check", ""},
    {"summary", "FILE", true},
    {"run-for-ms", "N", true},
};

int main(int argc, char** argv) {
  hostio::guard_standard_streams();
  const hostio::CommandLine line = hostio::parse_command_line(kOptions, argc, argv);
  if (line.help) {
    print_usage(stdout);
    return hostio::finish_standard_output(kProgram, 0);
  }
  auto usage_error = [](const std::string& message) {
    std::fprintf(stderr, "%s: %s\n\n", kProgram, message.c_str());
    print_usage(stderr);
    return 2;
  };
  if (!line.ok()) return usage_error(line.error);
  stiffis::firmware::FirmwareOptions options;
  for (const hostio::Argument& a : line.arguments) {
    if (a.option == nullptr) {
      return usage_error("unexpected argument '" + a.value + "'");
    } else if (a.is("check")) {
      options.check_only = true;
    } else if (a.is("config")) {
      options.config_path = a.value;
    } else if (a.is("summary")) {
      options.summary_path = a.value;
    } else if (a.is("run-for-ms")) {
      const auto ms = hostio::to_integer(a.value, 1, INT64_MAX);
      if (!ms) {
        std::fprintf(stderr, "%s: --run-for-ms needs a positive integer, got '%s'\n", kProgram,
                     a.value.c_str());
        return 2;
      }
      options.run_for_ms = *ms;
    }
  }
  if (options.config_path.empty()) return usage_error("--config FILE is required");
  return hostio::finish_standard_output(kProgram, stiffis::firmware::run_firmware(options));
}
