// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_stiffness(int, char**) {
  std::fprintf(stderr, "stiffis stiffness: not built yet\n");
  return 2;
}
