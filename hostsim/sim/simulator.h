#pragma once
// The simulator run: plays a trajectory (or replays a candump log) on a CAN interface, records
// every answer, then checks each one against the in-process pipeline and prints the report.
//
// Threads: the calling thread sends (paced by PeriodicClock); one receiver thread reads
// RESULT/STATUS/INDICES and the echo of our own JOINTS frames (kernel timestamps of both, so the
// latency is bus-to-bus and excludes the simulator's own scheduling). Expected answers are
// computed after the run, in sample order, by the same lib/cycle code the firmware runs.

#include "sim/expected_pipeline.h"
#include "sim/options.h"

namespace stiffis::hostsim {

/// Exit codes of the program.
enum ExitCode : int {
  kExitOk = 0,      ///< every answer matched, loss within --max-loss
  kExitFailed = 1,  ///< mismatch, loss, or an inconsistent fault injection
  kExitSetup = 2,   ///< bad usage, config, trajectory or interface
};

/// Runs the simulation described by `options` against `pipeline`; returns an ExitCode.
int run_simulation(const Options& options, const ExpectedPipeline& pipeline);

}  // namespace stiffis::hostsim
