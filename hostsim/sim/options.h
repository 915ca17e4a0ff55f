#pragma once
// Command line of stiffis-hostsim (see usage_text() for the full list).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/fault_plan.h"

namespace stiffis::hostsim {

/// What to play.
enum class TrajectoryKind : std::uint8_t { kPostures, kPolish, kJointSweep, kRandom, kCsv };

/// One trajectory segment of --trajectory (a comma-separated list is played in order).
struct TrajectorySpec {
  TrajectoryKind kind = TrajectoryKind::kPostures;  ///< generator
  std::string csv_path;                             ///< kCsv: the file
};

struct Options {
  std::string config_path;  ///< firmware config to mirror (--config), required
  std::string interface;    ///< --interface (default: the config's)
  double rate_hz = 500.0;   ///< --rate: joint samples per second
  std::vector<TrajectorySpec> trajectory{TrajectorySpec{}};  ///< --trajectory
  double hold_s = 1.0;                                       ///< --hold: seconds per study posture
  double segment_s = 4.0;                       ///< --segment-seconds: polish/sweep/random duration
  std::optional<std::uint64_t> samples;         ///< --samples: total, overrides the durations
  std::uint64_t seed = 1;                       ///< --seed for random postures
  double random_limit_deg = 360.0;              ///< --random-limit-deg
  std::optional<std::array<double, 3>> load_n;  ///< --load FX,FY,FZ: send LOAD frames
  std::optional<double> damping;                ///< --damping X: send PROCESS frames
  std::uint32_t latched_every = 100;            ///< --latched-every N: resend LOAD/PROCESS period
  FaultCounts faults{};                         ///< --faults, --burst-length, --stall-ms
  std::string csv_out;                          ///< --csv FILE: per-sample results
  std::string plot_out;                         ///< --plot FILE.svg
  bool table = false;                           ///< --table: per-segment table at the end
  std::string replay_path;                      ///< --replay FILE: candump -l log to play
  std::string record_path;                      ///< --record FILE: log every frame seen
  std::uint32_t drain_ms = 3000;                ///< --drain-ms: longest wait for the last answers
  std::uint64_t max_loss = 0;                   ///< --max-loss N: lost answers tolerated
  std::uint32_t start_wait_ms = 3000;           ///< --wait-firmware-ms: wait for the first STATUS
  bool progress = true;                         ///< --no-progress turns the stderr line off
  bool allow_mismatch = false;                  ///< --allow-mismatch: report but exit 0
};

/// Parse argv with the programs' one parser (hostio/command_line.h: `--name value` or
/// `--name=value`; a repeated option takes its last value); on failure returns nullopt with
/// `error` naming the option. `--help` sets `help`.
std::optional<Options> parse_options(int argc, char** argv, std::string& error, bool& help);

/// The --help text.
const char* usage_text();

}  // namespace stiffis::hostsim
