#pragma once
// SampleAssembler: turns the stream of input frames into joint samples and latched LOAD/PROCESS
// values, rejecting and counting everything else. The firmware feeds every received frame to
// push(); a push that returns kSampleReady has written a complete, consistent joint sample.
//
//   node::SampleAssembler assembler;              // once
//   assembler.configure(config);                  // canproto::validate(config.protocol) first
//   ...per received frame:
//   auto r = assembler.push(frame, rx_time_ns, sample);
//   if (r.status == node::AssembleStatus::kSampleReady) ...answer sample with
//       assembler.force_n() and assembler.damping_ratio()...
//
// Sequence rules. Terms: s = the frame's counter; R = the REFERENCE, the counter of the newest
// sample produced (kSampleReady); P = the OPEN sample, the stream's sample being assembled;
// L = the newest counter the stream started (R or later; gaps are counted from it);
// W = max_counter_delta; "a ahead of b" = (a - b) mod 256 in 1..127, "behind" = in 129..255.
//  * A sample is the three JOINTS frames (any order) with one counter, all within
//    max_sample_span_ns of the sample's first frame. Only then is kSampleReady returned, and
//    only then does the reference move (R := s). Nothing else moves it: a lone frame or a
//    partial sample may come from another sender, a complete consistent one cannot be faked by
//    noise (why: see "Foreign senders" below).
//  * Frame of P, part not yet seen: stored. Same part again, or any frame with s == R:
//    kDuplicate (ignored; the first copy wins, sample R is never answered twice).
//  * s ahead of R by 1..W (with no reference yet: of L by 0..W): a sample of the stream. While
//    P is open, s behind P is a late frame (kOutOfOrder; P is kept) and s ahead of P drops P
//    (one incomplete_samples). A sample newer than L counts one sequence_gaps event and
//    (s - L - 1) samples_missed when s - L > 1, and becomes L.
//  * s behind R by 1..W: a late frame (kOutOfOrder).
//  * Anything else, i.e. s more than W from R in either direction (with no reference yet: from
//    L), and not the counter of P or of the probe: kForeign, counted in foreign_frames. The
//    frame opens the PROBE, a second slot beside P (replacing an earlier probe); while it is
//    incomplete it leaves P, R and L alone. Frames with the probe's counter are stored there;
//    a probe that completes (three frames, one counter, within the span) is a consistent
//    sender: it is produced like any sample, becomes R and L (counted in resyncs, not as a
//    gap: the stream jumped, e.g. its sender restarted within resync_after_ns) and drops P.
//    A probe that does not complete is forgotten silently: its first frame is already counted.
//  * P (or the probe) whose first frame is older than max_sample_span_ns when the next JOINTS
//    frame arrives is closed before that frame is considered (P: one incomplete_samples). A
//    later frame with its counter then opens it afresh: it may be the first frame of that
//    counter from the stream after a foreign frame that used it, and the stream must not be
//    punished for that.
//  * No sequence judgement is possible after a silence: the first JOINTS frame ever, after
//    reset(), or after more than resync_after_ns without a JOINTS frame starts fresh (counted
//    in resyncs, not as a gap; an open sample then counts as incomplete) and there is no
//    reference until a sample completes. Keep resync_after_ns below 128 sample periods. A
//    clock stepping backwards counts as no time.
//  Examples (stream samples 10, 11, ... in order; F = a frame with another counter):
//    one whole sample lost -> 1 gap (1 missed); one frame of a sample lost -> 1 incomplete;
//    one frame sent twice -> 1 duplicate; a frame of sample n delayed after the first frame
//    of n+1 -> 1 incomplete (n) + 1 out of order (the late frame); the frames of one sample
//    permuted -> nothing counted.
//    10 | F=200 | 11: F is 1 foreign, 10 and 11 answered, nothing else counted.
//    10/0 F=200 10/1 10/2: F is 1 foreign, 10 answered (F is not stored in P).
//    10 | F=11 (near: indistinguishable from the stream) | 11 (after F's span): F opens P=11,
//      which closes as 1 incomplete; the real 11 opens it afresh and is answered.
//    10/0 F=12 10/1 10/2 | 11 | 12 (F near, inside sample 10): F drops P=10 and opens P=12
//      (the stream seems to have skipped 11: 1 gap, 1 missed), 10/1 and 10/2 are late (2 out
//      of order), P=12 closes (2 incomplete in all); 11 and 12 are answered. A near foreign
//      frame is counted as the stream faults it imitates, and costs the sample it overlaps.
//    after R=10, sample 200 complete (a jump): 1 foreign (its first frame), then answered,
//      R=200, 1 resync; the stream continues from 201.
//  Foreign senders. The CRC-8 covers the CAN ID and the payload, and the counter is per
//  stream, so another node on our IDs (a second robot, a replaying bridge) sends frames that
//  pass every decode check. AUTOSAR E2E grades a counter step as repeated (0), ok (1), ok with
//  some lost (2..MaxDeltaCounter) or wrong sequence (beyond), and after a wrong sequence adopts
//  the new counter, trusting the data again only after a number of in-step receptions
//  (SyncCounter). That adoption assumes one sender: the Data ID in the CRC keeps others out.
//  Here nothing keeps them out, so a frame beyond the window is not adopted at all, and
//  the evidence demanded before moving the reference is a complete consistent sample (three
//  frames, one counter, within the span), never one frame. W plays MaxDeltaCounter's part:
//  gaps of up to W - 1 samples are counted exactly; a larger jump is a resync.
//  * LOAD and PROCESS: the last frame that decoded kOk is latched; until the first one, the
//    configured defaults apply (load_is_default()/process_is_default() say which).
//  * Output-direction IDs (RESULT/STATUS/INDICES) and IDs of no message of ours count as
//    unknown_id.
//
// Units: times in ns on the caller's clock, angles rad, force N, damping ratio 1.
// Cost of push(): O(1) (one decode + constant bookkeeping: two sample slots of one joint vector
// each), no heap, no OS calls, no clocks (the caller passes the receive time). Memory: a
// fixed-size value, caller-owned. Errors: every refused frame is a PushResult and a counter,
// never a failure of the assembler. Re-entrancy: one instance per receiving thread; distinct
// instances are independent.

#include <array>
#include <cstdint>

#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/canproto/protocol.h>
#include <stiffis/kinematics/types.h>

namespace stiffis::node {

using canproto::DecodeStatus;
using canproto::Frame;
using canproto::ProtocolConfig;

// The wire carries the joints in pairs (JOINTS_12/34/56); the arm's joint count is the one
// constant, kinematics::kJointCount, and the protocol must cover it exactly.
static_assert(kinematics::kJointCount == 2 * 3, "three JOINTS frames of two angles each");

/// A complete joint sample.
struct JointSample {
  std::array<Scalar, kinematics::kJointCount> q_rad{};  ///< q1..q6 (rad), 1 urad resolution
  std::uint8_t sequence = 0;                            ///< the counter shared by its three frames
  std::int64_t first_frame_ns = 0;  ///< receive time of its first frame (caller's clock)
  std::int64_t last_frame_ns = 0;   ///< receive time of the completing frame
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
  std::uint32_t foreign_frames = 0;      ///< kForeign returned: valid, counter of no sample
  std::uint32_t incomplete_samples = 0;  ///< started samples dropped before completion
  std::uint32_t resyncs = 0;             ///< fresh starts (first frame, reset, after silence)
  std::uint32_t load_latched = 0;        ///< LOAD frames latched
  std::uint32_t process_latched = 0;     ///< PROCESS frames latched
};

/// Set-up of an assembler (the "Model"; copied in configure()).
struct AssemblerConfig {
  ProtocolConfig protocol{};                         ///< IDs and decode limits
  std::array<Scalar, 3> default_force_n{0, -50, 0};  ///< LOAD until the first one (N)
  Scalar default_damping_ratio = Scalar(0.05);       ///< PROCESS until the first one
  std::int64_t max_sample_span_ns = 1'000'000;       ///< first to last frame of one sample
  std::int64_t resync_after_ns = 100'000'000;        ///< silence that resets sequence tracking
  /// W of the rules: counters within this many samples of the reference belong to the stream
  /// (1..127). Larger: bigger gaps counted as gaps; smaller: fewer foreign frames taken for
  /// the stream's (2W + 1 of the 256 counters are "near").
  std::uint8_t max_counter_delta = 16;
};

/// What push() did with a frame.
enum class AssembleStatus : std::uint8_t {
  kSampleReady,     ///< the frame completed a joint sample; `sample` written
  kPartStored,      ///< a JOINTS frame stored; its sample is not complete yet
  kLoadLatched,     ///< LOAD latched
  kProcessLatched,  ///< PROCESS latched
  kDuplicate,       ///< ignored: see the rules above
  kOutOfOrder,      ///< ignored: a late frame (see the rules above)
  kRejected,        ///< the decoder refused it: PushResult::decode says why
  kForeign,         ///< valid, but its counter fits no sample of the stream: held in the probe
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
  [[nodiscard]] const std::array<Scalar, 3>& force_n() const { return force_n_; }
  /// The latched (or default) damping ratio.
  [[nodiscard]] Scalar damping_ratio() const { return damping_ratio_; }
  /// True until the first valid LOAD frame.
  [[nodiscard]] bool load_is_default() const { return load_is_default_; }
  /// True until the first valid PROCESS frame.
  [[nodiscard]] bool process_is_default() const { return process_is_default_; }
  /// Counters since construction / reset_counters().
  [[nodiscard]] const AssemblerCounters& counters() const { return counters_; }
  /// The configuration in use.
  [[nodiscard]] const AssemblerConfig& config() const { return config_; }

 private:
  // One sample being assembled: the stream's open sample, or the probe.
  struct Slot {
    std::array<Scalar, kinematics::kJointCount> q_rad{};
    std::int64_t first_ns = 0;
    std::uint8_t sequence = 0;
    std::uint8_t parts = 0;  // bit p: JOINTS pair p received
    bool open = false;
  };

  PushResult push_joints(const canproto::JointsMessage& m, std::int64_t rx_time_ns,
                         JointSample& sample);
  PushResult store(Slot& slot, const canproto::JointsMessage& m, std::int64_t rx_time_ns,
                   JointSample& sample, PushResult r);
  void drop_open(PushResult& r);

  AssemblerConfig config_{};
  AssemblerCounters counters_{};
  Slot open_{};   // P of the rules
  Slot probe_{};  // frames of a counter far from the stream
  std::array<Scalar, 3> force_n_{};
  Scalar damping_ratio_ = 0;
  std::int64_t last_joint_frame_ns_ = 0;
  std::uint8_t reference_ = 0;       // R of the rules
  std::uint8_t newest_started_ = 0;  // L of the rules
  bool tracking_ = false;            // L is meaningful
  bool referenced_ = false;          // R is meaningful
  bool load_is_default_ = true;
  bool process_is_default_ = true;
};

/// Static name of an AssembleStatus.
[[nodiscard]] const char* to_string(AssembleStatus status);

}  // namespace stiffis::node
