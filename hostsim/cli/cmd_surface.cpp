// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_surface(int, char**) {
  std::fprintf(stderr, "stiffis surface: not built yet\n");
  return 2;
}
