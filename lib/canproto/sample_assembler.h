#pragma once
// SampleAssembler: turns the stream of input frames into joint samples and latched LOAD/PROCESS
// values, rejecting and counting everything else. The firmware feeds every received frame to
// push(); a push that returns kSampleReady has written a complete, consistent joint sample.
//
//   canproto::SampleAssembler assembler;          // once
//   assembler.configure(config);                  // validate(config.protocol) first
//   ...per received frame:
//   auto r = assembler.push(frame, rx_time_ns, sample);
//   if (r.status == canproto::AssembleStatus::kSampleReady) compute(sample, assembler.load(), ...);
//
// Sequence rules (s = frame's counter, L = counter of the newest sample STARTED, complete or
// not; d = (s - L) mod 256):
//  * A sample is the three JOINTS frames (any order) with one counter, all within
//    max_sample_span_ns of the sample's first frame. Only then is kSampleReady returned.
//  * Frame for the sample in progress (s == L), part not yet seen: stored.
//  * Same part again for the sample in progress, or any frame of an already completed sample
//    (s == L after completion): kDuplicate (ignored; the first copy wins).
//  * d in 1..127: a newer sample starts. If the previous one was incomplete it is dropped and
//    counted once in incomplete_samples (a "mixed" sample can therefore never be produced).
//    If d > 1, one sequence_gaps event and d - 1 samples_missed are counted.
//  * d in 128..255: an older frame: kOutOfOrder (ignored; the sample in progress is kept).
//  * A sample in progress whose first frame is older than max_sample_span_ns when the next
//    JOINTS frame arrives is dropped as incomplete before that frame is considered; later
//    frames with its counter are late: kOutOfOrder.
//  * No sequence judgement is possible after a silence: the first JOINTS frame ever, after
//    reset(), or after more than resync_after_ns without a JOINTS frame starts fresh (counted
//    in resyncs, not as a gap; a sample in progress then counts as incomplete). Keep
//    resync_after_ns below 128 sample periods. A clock stepping backwards counts as no time.
//  Examples: one whole sample lost -> 1 gap (1 missed); one frame of a sample lost -> 1
//  incomplete; one frame sent twice -> 1 duplicate; a frame of sample n delayed after the first
//  frame of n+1 -> 1 incomplete (n) + 1 out of order (the late frame); the frames of one sample
//  permuted -> nothing counted. LOAD/PROCESS counters are not sequence-checked.
//  * LOAD and PROCESS: the last frame that decoded kOk is latched; until the first one, the
//    configured defaults apply (load_is_default()/process_is_default() say which).
//  * Output-direction IDs (RESULT/STATUS/INDICES) and foreign IDs count as unknown_id.
//
// Cost of push(): O(1) (one decode + constant bookkeeping), no heap, no OS calls, no clocks
// (the caller passes the receive time). Memory: sizeof(SampleAssembler) < 256 bytes.
// Re-entrancy: one instance per receiving thread; distinct instances are independent.

#include <array>
#include <cstdint>

#include "canproto/frame.h"
#include "canproto/messages.h"
#include "canproto/protocol.h"

namespace stiffis::canproto {

/// Number of joints in a sample.
inline constexpr int kJointCount = 6;

/// A complete joint sample.
struct JointSample {
  std::array<double, kJointCount> q_rad{};  ///< q1..q6 (rad), as decoded (1 urad resolution)
  std::uint8_t sequence = 0;                ///< the counter shared by its three frames
  std::int64_t first_frame_ns = 0;          ///< receive time of its first frame (caller's clock)
  std::int64_t last_frame_ns = 0;           ///< receive time of the completing frame
};

/// Error and traffic counters, one per cause (libcanard style: plain uint32, wrap after 2^32).
struct AssemblerCounters {
  std::uint32_t frames_accepted = 0;     ///< frames that decoded kOk and were used or latched
  std::uint32_t unknown_id = 0;          ///< not an input message of this protocol
  std::uint32_t wrong_dlc = 0;           ///< DecodeStatus::kWrongDlc
  std::uint32_t bad_crc = 0;             ///< DecodeStatus::kBadCrc
  std::uint32_t reserved_nonzero = 0;    ///< DecodeStatus::kReservedNonzero
  std::uint32_t out_of_range = 0;        ///< DecodeStatus::kOutOfRange
  std::uint32_t samples_complete = 0;    ///< kSampleReady returned
  std::uint32_t sequence_gaps = 0;       ///< events: a new sample started more than 1 ahead
  std::uint32_t samples_missed = 0;      ///< sum over gap events of (d - 1)
  std::uint32_t duplicates = 0;          ///< kDuplicate returned
  std::uint32_t out_of_order = 0;        ///< kOutOfOrder returned
  std::uint32_t incomplete_samples = 0;  ///< started samples dropped before completion
  std::uint32_t resyncs = 0;             ///< fresh starts (first frame, reset, after silence)
  std::uint32_t load_latched = 0;        ///< LOAD frames latched
  std::uint32_t process_latched = 0;     ///< PROCESS frames latched
};

/// Set-up of an assembler (the "Model"; copied in configure()).
struct AssemblerConfig {
  ProtocolConfig protocol{};                               ///< IDs and decode limits
  std::array<double, 3> default_force_n{0.0, -50.0, 0.0};  ///< LOAD until the first one (N)
  double default_damping_ratio = 0.05;                     ///< PROCESS until the first one
  std::int64_t max_sample_span_ns = 1'000'000;             ///< first to last frame of one sample
  std::int64_t resync_after_ns = 100'000'000;  ///< silence that resets sequence tracking
};

/// What push() did with a frame.
enum class AssembleStatus : std::uint8_t {
  kSampleReady,     ///< the frame completed a joint sample; `sample` written
  kPartStored,      ///< a JOINTS frame stored; its sample is not complete yet
  kLoadLatched,     ///< LOAD latched
  kProcessLatched,  ///< PROCESS latched
  kDuplicate,       ///< ignored: see the rules above
  kOutOfOrder,      ///< ignored: older than the newest sample started
  kRejected,        ///< the decoder refused it: PushResult::decode says why
};

/// Bits of PushResult::events: things noticed while handling this frame.
enum AssembleEvent : std::uint8_t {
  kEventGap = 1u << 0,         ///< this frame revealed a sequence gap
  kEventIncomplete = 1u << 1,  ///< an incomplete sample was dropped
  kEventResync = 1u << 2,      ///< sequence tracking started fresh
};

/// Outcome of one push().
struct PushResult {
  AssembleStatus status = AssembleStatus::kRejected;  ///< what happened to the frame
  DecodeStatus decode = DecodeStatus::kOk;            ///< the decoder's verdict
  std::uint8_t events = 0;                            ///< AssembleEvent bits
};

class SampleAssembler {
 public:
  /// Default configuration (default IDs and defaults above).
  SampleAssembler();
  /// Replace the configuration (call validate(config.protocol) first) and reset().
  void configure(const AssemblerConfig& config);
  /// Forget the sample in progress, the sequence history and the latched values (defaults
  /// apply again). Counters are kept; clear them with reset_counters().
  void reset();
  /// Zero all counters.
  void reset_counters() { counters_ = {}; }

  /// Handle one received frame. `rx_time_ns` is its receive time on any monotonic-enough clock
  /// (kernel timestamp or CLOCK_MONOTONIC), used only for span/resync. On kSampleReady writes
  /// `sample`; otherwise `sample` is untouched.
  [[nodiscard]] PushResult push(const Frame& frame, std::int64_t rx_time_ns, JointSample& sample);

  /// The latched (or default) force at the flange, base frame (N).
  [[nodiscard]] const std::array<double, 3>& force_n() const { return force_n_; }
  /// The latched (or default) damping ratio.
  [[nodiscard]] double damping_ratio() const { return damping_ratio_; }
  /// True until the first valid LOAD frame.
  [[nodiscard]] bool load_is_default() const { return load_is_default_; }
  /// True until the first valid PROCESS frame.
  [[nodiscard]] bool process_is_default() const { return process_is_default_; }
  /// Counters since construction / reset_counters().
  [[nodiscard]] const AssemblerCounters& counters() const { return counters_; }
  /// The configuration in use.
  [[nodiscard]] const AssemblerConfig& config() const { return config_; }

 private:
  PushResult push_joints(const JointsMessage& m, std::int64_t rx_time_ns, JointSample& sample);

  AssemblerConfig config_{};
  AssemblerCounters counters_{};
  std::array<double, kJointCount> pending_q_rad_{};  // the sample in progress
  std::array<double, 3> force_n_{};
  double damping_ratio_ = 0.0;
  std::int64_t pending_first_ns_ = 0;
  std::int64_t last_joint_frame_ns_ = 0;
  std::uint8_t pending_sequence_ = 0;  // L of the rules
  std::uint8_t pending_parts_ = 0;     // bit p: JOINTS pair p received for L
  bool tracking_ = false;              // L is meaningful
  bool pending_complete_ = false;      // sample L was produced
  bool pending_dropped_ = false;       // sample L was dropped for exceeding its span
  bool load_is_default_ = true;
  bool process_is_default_ = true;
};

/// Static name of an AssembleStatus.
[[nodiscard]] const char* to_string(AssembleStatus status);

}  // namespace stiffis::canproto
