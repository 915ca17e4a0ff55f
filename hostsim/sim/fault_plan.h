#pragma once
// Fault injection with exact counts. Each fault kind is injected into a given number of joint
// samples; the samples are chosen before the run, spread evenly over the trajectory with clean
// samples around each one (so no two faults interact and the firmware's counters move by an
// exactly known amount per fault). The plan is deterministic: same counts and length, same
// samples.
//
// What each fault does to the frames of its sample (sequence s), and what the firmware must see:
// (counter names are node::AssemblerCounters'; every other sample is clean):
//   drop       JOINTS_34 of s is not sent               -> incomplete_samples +1; s unanswered
//   crc        JOINTS_34 of s has its CRC byte flipped  -> bad_crc +1, incomplete_samples +1
//   duplicate  JOINTS_34 of s is sent twice in a row    -> duplicates +1; s answered once
//   reorder    JOINTS_56 of s is sent after JOINTS_12 of s+1 (one period late)
//                                                       -> incomplete_samples +1 (s),
//                                                          out_of_order +1 (the late frame)
//   truncate   JOINTS_34 of s is sent with DLC 7        -> wrong_dlc +1, incomplete_samples +1
//   gap        all three frames of s are not sent       -> sequence_gaps +1, samples_missed +1
//   burst      s .. s+burst_length-1 are sent back to back without pacing -> all answered
//   stall      nothing is sent for stall_ms after s     -> one stale-input episode (STATUS
//              state 1) in the firmware; s+1 answered
//   foreign    s is sent normally; a quarter period later a "foreign node" sends one
//              well-formed JOINTS frame (valid CRC, in-range angles) with a counter unrelated
//              to the stream's: s + 64 + (73 s mod 128), i.e. 64..191 ahead, far from any
//              counter the stream can have soon -> foreign_frames +1; s and s+1 answered (the
//              frame overlaps no sample)
// Noise (noise_per_sample > 0, not a fault kind): half a period after every sample, that many
// frames with random DLC and data on the JOINTS IDs or on IDs of no message of ours; never
// decodable (a DLC-8 one on a JOINTS ID always has a wrong CRC) -> wrong_dlc / bad_crc by cause.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stiffis::hostsim {

enum class FaultKind : std::uint8_t {
  kDrop,
  kCorruptCrc,
  kDuplicate,
  kReorder,
  kTruncateDlc,
  kGap,
  kBurst,
  kStall,
  kForeign,
};
inline constexpr std::size_t kFaultKindCount = 9;  ///< number of FaultKind values

/// Command-line / summary spelling: "drop", "crc", "duplicate", "reorder", "truncate", "gap",
/// "burst", "stall", "foreign".
[[nodiscard]] const char* fault_name(FaultKind kind);
/// Inverse of fault_name(); nullopt when unknown.
[[nodiscard]] std::optional<FaultKind> parse_fault_name(std::string_view name);

/// How many of each fault to inject, and the shape of the timed ones.
struct FaultCounts {
  std::array<std::uint32_t, kFaultKindCount> count{};  ///< per FaultKind
  std::uint32_t burst_length = 16;                     ///< samples per burst (sent back to back)
  std::uint32_t stall_ms = 50;  ///< pause per stall, ms (choose > the firmware's stale timeout)
  std::uint32_t noise_per_sample = 0;  ///< undecodable frames after every sample (see above)

  [[nodiscard]] std::uint32_t total() const;
  /// Parse "KIND=N[,KIND=N...]" (e.g. "drop=5,crc=3"); false and `error` on bad input.
  bool parse(std::string_view spec, std::string& error);
};

/// The per-sample schedule: fault_at[i] is the fault injected at sample i, if any. A reorder at i
/// also involves sample i+1; a burst at i covers i .. i+burst_length-1.
class FaultPlan {
 public:
  /// Clean samples kept before the first fault (the firmware settles, latched frames arrive).
  static constexpr std::size_t kLeadIn = 20;
  /// Clean samples after every fault (and after a burst's last sample) before the next one.
  static constexpr std::size_t kGuard = 8;

  /// Builds the schedule for a trajectory of `samples`; nullopt and `error` when the faults
  /// do not fit (each needs its guard band: lengthen the run or lower the counts).
  static std::optional<FaultPlan> make(const FaultCounts& counts, std::size_t samples,
                                       std::string& error);
  /// The fault scheduled at sample `index`, if any.
  [[nodiscard]] std::optional<FaultKind> at(std::size_t index) const;
  /// The counts the plan was made from.
  [[nodiscard]] const FaultCounts& counts() const { return counts_; }

 private:
  FaultCounts counts_{};
  std::vector<std::int8_t> fault_at_;  // -1 = clean, else FaultKind
};

}  // namespace stiffis::hostsim
