// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_eval(int, char**) {
  std::fprintf(stderr, "stiffis eval: not built yet\n");
  return 2;
}
