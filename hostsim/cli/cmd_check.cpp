// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_check(int, char**) {
  std::fprintf(stderr, "stiffis check: not built yet\n");
  return 2;
}
