// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_calibrate(int, char**) {
  std::fprintf(stderr, "stiffis calibrate: not built yet\n");
  return 2;
}
