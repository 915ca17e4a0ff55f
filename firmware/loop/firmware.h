#pragma once
// The firmware process: start-up (config, robot, rules, sockets, real-time set-up), the two
// real-time threads (receive cycle, supervision), the main thread (signals, hot reload, log
// drain) and the summary at the end.
//
// Threads: the two real-time ones of loop/realtime_threads.h (stiffis-rx, stiffis-sup), and
//   main         normal priority: signalfd (SIGHUP reload, SIGUSR1 statistics, SIGINT/SIGTERM
//                stop), rule loading into the spare slot, draining the threads' log rings to
//                stderr, formatting the statistics the threads hand over (StatsHandoff).

#include <cstdint>
#include <string>

namespace stiffis::firmware {

/// Command-line options of stiffis-firmware.
struct FirmwareOptions {
  std::string config_path;      ///< --config FILE (required)
  std::string summary_path;     ///< --summary FILE: also write the summary there
  std::int64_t run_for_ms = 0;  ///< --run-for-ms N: stop by itself after N ms (0 = until signal)
  bool check_only = false;      ///< --check: validate config, robot and rules, then exit
};

/// Run the firmware; returns the process exit code (0 clean stop, 1 start-up error).
int run_firmware(const FirmwareOptions& options);

}  // namespace stiffis::firmware
