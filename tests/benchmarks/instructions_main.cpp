// Instruction-count driver for callgrind: `stiffis-bench-ops ID N` sets up workload ID and runs
// N operations; `--list` prints the ids with item and implementation; `--footprint` prints the
// fixed structures' sizes. The report runs it twice per item (N1, N2) under callgrind and takes
// (I(N2) - I(N1)) / (N2 - N1): set-up cost cancels, what remains is the steady-state cost per op.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "workloads.h"

int main(int argc, char** argv) {
  using stiffis::bench::workloads;
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    for (const auto& w : workloads())
      std::printf("%s\t%s\t%s\n", w.id.c_str(), w.impl.c_str(), w.item.c_str());
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--footprint") == 0) {
    for (const auto& f : stiffis::bench::footprints())
      std::printf("%s\t%zu\n", f.what.c_str(), f.bytes);
    return 0;
  }
  if (argc != 3) {
    std::fprintf(stderr, "usage: stiffis-bench-ops ID N | --list | --footprint\n");
    return 2;
  }
  char* end = nullptr;
  const unsigned long n = std::strtoul(argv[2], &end, 10);
  if (end == argv[2] || *end != '\0') {
    std::fprintf(stderr, "stiffis-bench-ops: N must be a whole number, got '%s'\n", argv[2]);
    return 2;
  }
  for (const auto& w : workloads()) {
    if (w.id != argv[1]) continue;
    auto workload = w.make();
    volatile double sink = 0;
    for (unsigned long i = 0; i < n; ++i) sink = sink + workload->step(i);
    return 0;
  }
  std::fprintf(stderr, "stiffis-bench-ops: unknown workload '%s' (see --list)\n", argv[1]);
  return 2;
}
