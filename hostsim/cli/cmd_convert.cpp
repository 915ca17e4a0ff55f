// Placeholder until this subcommand lands; replaced by its implementation.
#include <cstdio>

#include "commands.h"

int stiffis::cli::run_convert(int, char**) {
  std::fprintf(stderr, "stiffis convert: not built yet\n");
  return 2;
}
