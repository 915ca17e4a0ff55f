// Google Benchmark front end: one benchmark per workload, named by its id, with a counter of
// heap allocations per operation (must read 0 for every stiffis item).
#include <benchmark/benchmark.h>

#include "allocation_counter.h"
#include "workloads.h"

namespace {

void run(benchmark::State& state, const stiffis::bench::WorkloadInfo* info) {
  auto workload = info->make();
  std::size_t i = 0;
  for (std::size_t warm = 0; warm < stiffis::bench::kInputCount; ++warm) workload->step(warm);
  stiffis::test::AllocationScope scope;
  for (auto _ : state) benchmark::DoNotOptimize(workload->step(i++));
  state.counters["allocs_per_op"] =
      benchmark::Counter(static_cast<double>(scope.count()) / static_cast<double>(i));
}

}  // namespace

int main(int argc, char** argv) {
  for (const auto& w : stiffis::bench::workloads())
    benchmark::RegisterBenchmark(w.id.c_str(), run, &w);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
