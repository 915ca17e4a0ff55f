// `stiffis SUBCOMMAND ...`: dispatch only; every subcommand parses its own arguments.
#include <cstdio>
#include <cstring>
#include <string>

#include "commands.h"
#include "hostio/standard_output.h"

namespace {

struct Subcommand {
  const char* name;
  int (*run)(int, char**);
  const char* summary;
};

constexpr Subcommand kSubcommands[] = {
    {"check", stiffis::cli::run_check, "parse and lint a rule file (.fcl or .fis)"},
    {"eval", stiffis::cli::run_eval, "evaluate a rule file once (--set) or over CSV on stdin"},
    {"convert", stiffis::cli::run_convert, "convert between FCL and MATLAB .fis"},
    {"surface", stiffis::cli::run_surface, "plot a control surface or membership functions"},
    {"kin", stiffis::cli::run_kin, "forward kinematics and Jacobian per posture (CSV)"},
    {"stiffness", stiffis::cli::run_stiffness, "Cartesian stiffness and indices per posture (CSV)"},
    {"calibrate", stiffis::cli::run_calibrate, "identify joint stiffness from measurements"},
    {"studio", stiffis::cli::run_studio, "serve the rule editor page on 127.0.0.1"},
};

void print_usage(std::FILE* to) {
  std::fprintf(to, "usage: stiffis SUBCOMMAND [ARGS...]   (stiffis SUBCOMMAND --help)\n\n");
  for (const auto& s : kSubcommands) std::fprintf(to, "  %-10s %s\n", s.name, s.summary);
}

}  // namespace

int main(int argc, char** argv) {
  stiffis::hostio::guard_standard_streams();
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  if (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
    print_usage(stdout);
    return stiffis::hostio::finish_standard_output("stiffis", 0);
  }
  for (const auto& s : kSubcommands) {
    if (std::strcmp(argv[1], s.name) == 0) {
      const int code = s.run(argc - 1, argv + 1);
      return stiffis::hostio::finish_standard_output((std::string("stiffis ") + s.name).c_str(),
                                                     code);
    }
  }
  std::fprintf(stderr, "stiffis: unknown subcommand '%s'\n\n", argv[1]);
  print_usage(stderr);
  return 2;
}
