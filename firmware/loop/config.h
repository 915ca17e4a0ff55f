#pragma once
// The firmware's configuration file: `key = value` lines, `#` starts a comment, blank lines are
// ignored, every key at most once, unknown keys are errors. Parsing happens at start-up (it may
// allocate); errors are compiler style, `FILE:LINE: error: ...`, naming the key and the value.
// The shipped, documented example is firmware/stiffis.conf.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <stiffis/cycle/input_binding.h>
#include <stiffis/planner/tool_axis_search.h>

namespace stiffis::firmware {

/// `input.NAME = QUANTITY`: fuzzy input NAME is fed the kernel quantity QUANTITY.
struct ConfiguredBinding {
  std::string input_name;    ///< name of the fuzzy input variable in the rule file
  cycle::Quantity quantity;  ///< what it receives each cycle
  std::uint32_t line = 0;    ///< the line that set it (0 for the built-in default bindings)
};

/// Largest advice.samples: the tool-axis search's capacity.
inline constexpr std::uint16_t kMaxAdviceSamples = planner::kMaxToolAxisSamples;

/// `advice.*`: the in-loop posture hint, an ADVICE frame after the RESULT frames of every
/// `every_n_cycles`-th published sample (docs/protocol.md). Off by default, so a config without
/// these keys behaves, and answers byte for byte, as before.
struct AdviceConfig {
  bool enabled = false;              ///< advice.enabled = true|false
  std::uint16_t samples = 36;        ///< advice.samples: rotations tried, 1..kMaxAdviceSamples
  std::uint32_t every_n_cycles = 1;  ///< advice.every_n_cycles: search on every k-th sample
  /// advice.objective: what the search maximises (working_stiffness, normal_stiffness or
  /// min_stiffness: the stiffness quantities the search can rank, all N/mm).
  cycle::Quantity objective = cycle::Quantity::kWorkingStiffness;
  double range_deg = 360.0;  ///< advice.range_deg: span searched, centred on the current rotation
};

/// Everything the firmware reads from its config file. Defaults are the shipped values.
struct FirmwareConfig {
  std::string source_file;  ///< the config file's path (relative paths below are resolved
                            ///< against its directory)

  std::string can_interface = "vcan0";   ///< SocketCAN interface name (<= 15 characters)
  std::uint16_t input_base_id = 0x110;   ///< JOINTS_12; JOINTS_34..PROCESS follow (+1..+4)
  std::uint16_t output_base_id = 0x190;  ///< RESULT; STATUS, INDICES, ADVICE follow (+1..+3)
  /// Receive socket buffer asked of the kernel, bytes (0 = kernel default): what a descheduled
  /// receive thread can fall behind by without a frame lost.
  std::uint32_t can_receive_buffer_bytes = 1 << 20;

  std::string robot_model = "ur5e";  ///< preset name, used when robot_file is empty
  std::string robot_file;            ///< plain-text 6R robot file (resolved path), or empty
  /// Per-joint stiffness override (N m/rad); replaces the model's values when set.
  std::optional<std::array<double, 6>> joint_stiffness_nm_per_rad;

  std::string rule_file;  ///< FCL or .fis rule file (resolved path); required

  std::array<double, 3> working_load_n{0.0, -50.0, 0.0};  ///< force at the flange, base frame,
                                                          ///< until a LOAD frame arrives
  double damping_ratio = 0.05;  ///< damping until a PROCESS frame arrives (dimensionless)
  std::array<double, 3> surface_normal{0.0, 1.0, 0.0};  ///< for the normal stiffness index
                                                        ///< (normalised by the parser)

  std::uint32_t sample_span_us = 1000;     ///< first to last JOINTS frame of one sample, at most
  std::uint32_t stale_timeout_us = 10000;  ///< no complete sample for this long: "stale"
  std::uint32_t supervision_period_us = 2000;  ///< STATUS period (UR e-Series: 2 ms)
  std::uint32_t deadline_us = 1000;  ///< a cycle computing longer than this flags an overrun

  /// A compact stats line on stderr (the journal under systemd) every this many seconds; 0 = off.
  std::uint32_t stats_interval_s = 0;

  int cpu = -1;       ///< CPU for the real-time threads, -1 = no affinity
  int priority = 80;  ///< SCHED_FIFO priority 1..99; 0 = stay SCHED_OTHER

  AdviceConfig advice{};  ///< the posture hint (advice.*)

  std::string stability_output = "stability";  ///< fuzzy output published as RESULT stability
  std::vector<ConfiguredBinding> bindings;     ///< fuzzy input -> kernel quantity (>= 1)

  /// Keys set explicitly in the file, in file order (later errors cite their lines).
  std::vector<std::pair<std::string, std::uint32_t>> set_keys;

  /// Where `key` was set ("FILE:LINE"), or just "FILE" when the default applies.
  [[nodiscard]] std::string where(std::string_view key) const;
};

/// Outcome of parsing: either a config or one error message ("FILE:LINE: error: ...").
struct ConfigResult {
  std::optional<FirmwareConfig> config;  ///< set on success
  std::string error;                     ///< set on failure, no trailing newline
};

/// Parse `text` as the contents of the file `file_name` (used in messages and to resolve the
/// relative paths of rule_file and robot_file). Stops at the first error.
[[nodiscard]] ConfigResult parse_config(std::string_view text, const std::string& file_name);

/// Read (hostio::read_file, at most kConfigFileLimit) and parse the file at `path`. An
/// unreadable file, a directory or a device is an error naming it and the reason. A leading
/// UTF-8 byte-order mark is skipped.
[[nodiscard]] ConfigResult load_config(const std::string& path);

/// The keys the parser accepts, one per line, with their value syntax (for `--help`).
[[nodiscard]] const char* config_key_summary();

}  // namespace stiffis::firmware
