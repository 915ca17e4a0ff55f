// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_kin(int, char**) {
  std::fprintf(stderr, "stiffis kin: not built yet\n");
  return 2;
}
