#pragma once
// The body of the real-time receive loop, separated from the socket and the thread so that a
// test can run exactly this code under the counting allocator: each received frame goes
// decode -> assemble -> (on a complete sample) pipeline -> encode -> send, in the same call.
//
//   ReceiveCycle cycle(setup, rules, shared);      // start-up
//   ...per wake-up:  cycle.begin_wakeup();         // adopts a hot-reloaded rule set
//   ...per frame:    cycle.on_frame(frame, rx_monotonic_ns, sink);
//
// Cost per frame: one assembler push; per complete sample additionally one pipeline run, two
// encodes, one send of RESULT + INDICES together and two clock reads. No heap, no locks, no
// blocking (the sink must not block either; CanSocket::send never does). Single-threaded: one
// thread owns a ReceiveCycle.

#include <cstddef>
#include <cstdint>
#include <span>

#include <stiffis/canproto/frame.h>
#include <stiffis/canproto/sample_assembler.h>
#include <stiffis/cycle/latency_histogram.h>
#include <stiffis/cycle/pipeline.h>
#include "loop/rule_exchange.h"
#include "loop/shared_state.h"

namespace stiffis::firmware {

/// Where the cycle's frames go: the CAN socket in the firmware, a buffer in tests.
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Queue `frames` in order without blocking; returns how many were queued (always a prefix;
  /// the sink counts why the rest was dropped). The firmware's sink is one sendmmsg().
  virtual std::size_t send(std::span<const canproto::Frame> frames) = 0;
};

/// Set-up of a ReceiveCycle (copied).
struct ReceiveSetup {
  const cycle::Model* model = nullptr;    ///< prepared pipeline model (outlives the cycle)
  canproto::AssemblerConfig assembler{};  ///< protocol, defaults, span and resync times
  std::int64_t deadline_ns = 1'000'000;   ///< compute time above this raises a deadline overrun
};

/// Counters of the receive cycle (64-bit: a firmware runs for months).
struct ReceiveCounters {
  std::uint64_t wakeups = 0;            ///< begin_wakeup() calls
  std::uint64_t frames = 0;             ///< on_frame() calls
  std::uint64_t samples = 0;            ///< complete joint samples processed (cycles)
  std::uint64_t results_sent = 0;       ///< RESULT frames queued
  std::uint64_t indices_sent = 0;       ///< INDICES frames queued
  std::uint64_t send_dropped = 0;       ///< RESULT/INDICES the sink refused
  std::uint64_t not_published = 0;      ///< samples without an answer (kernel/engine refused)
  std::uint64_t output_saturated = 0;   ///< samples with a RESULT/INDICES value saturated
  std::uint64_t deadline_overruns = 0;  ///< samples whose compute time exceeded the deadline
  std::uint64_t rules_adopted = 0;      ///< hot-reloaded rule sets taken into use
};

class ReceiveCycle {
 public:
  ReceiveCycle(const ReceiveSetup& setup, RuleExchange& rules, SharedState& shared);

  /// Call at the top of every wake-up, before any on_frame(): takes a newly published rule set
  /// (between samples, never inside one) and raises the "rules reloaded" flag when it did.
  void begin_wakeup();

  /// Handle one received frame; `rx_ns` is its receive time on CLOCK_MONOTONIC.
  void on_frame(const canproto::Frame& frame, std::int64_t rx_ns, FrameSink& sink);

  /// Record a wake-up latency: first frame's kernel receive time to the thread running (ns).
  void record_wake_latency(std::int64_t latency_ns);

  [[nodiscard]] const ReceiveCounters& counters() const { return counters_; }  ///< own counters
  /// Decode/assembly counters (bad CRC, DLC, gaps, duplicates, ...).
  [[nodiscard]] const canproto::AssemblerCounters& assembler_counters() const {
    return assembler_.counters();
  }
  /// Pipeline counters (singular, no rule fired, clamped, rejected, ...).
  [[nodiscard]] const cycle::Counters& pipeline_counters() const { return workspace_.counters; }
  /// Sample complete -> RESULT and INDICES queued (ns).
  [[nodiscard]] const cycle::LatencyHistogram& compute_time() const { return compute_ns_; }
  /// Kernel receive time of the first frame of a wake-up -> thread running (ns).
  [[nodiscard]] const cycle::LatencyHistogram& wake_latency() const { return wake_ns_; }
  /// Kernel receive time of a sample's completing frame -> RESULT queued (ns).
  [[nodiscard]] const cycle::LatencyHistogram& answer_latency() const { return answer_ns_; }
  /// The last result computed (for tests and diagnostics).
  [[nodiscard]] const cycle::Result& last_result() const { return result_; }
  /// The latched force and damping in use.
  [[nodiscard]] const canproto::SampleAssembler& assembler() const { return assembler_; }

 private:
  void answer(const canproto::JointSample& sample, FrameSink& sink);

  ReceiveSetup setup_;
  RuleExchange& rules_;
  SharedState& shared_;
  cycle::PreparedRules* active_ = nullptr;
  canproto::SampleAssembler assembler_;
  cycle::Workspace workspace_;
  cycle::Result result_;
  cycle::ResultFrames frames_;
  canproto::JointSample sample_;
  ReceiveCounters counters_;
  cycle::LatencyHistogram compute_ns_;
  cycle::LatencyHistogram wake_ns_;
  cycle::LatencyHistogram answer_ns_;
};

/// CLOCK_MONOTONIC now, ns.
[[nodiscard]] std::int64_t monotonic_ns();
/// CLOCK_REALTIME now, ns (the clock of SocketCAN's kernel timestamps).
[[nodiscard]] std::int64_t realtime_ns();

/// The clocks KernelTimeMapper reads. The defaults are the system's; a test passes its own to
/// step the realtime clock, which it cannot do to the system's without privileges.
struct ClockReaders {
  std::int64_t (*monotonic)() = &monotonic_ns;  ///< CLOCK_MONOTONIC, ns
  std::int64_t (*realtime)() = &realtime_ns;    ///< CLOCK_REALTIME, ns
};

/// CLOCK_REALTIME minus CLOCK_MONOTONIC, estimated from `pairs` back-to-back reads
/// (monotonic, realtime, monotonic): the narrowest bracket wins, so a thread preempted during
/// one read pair does not shift the estimate. `bracket_ns` receives that bracket's width (the
/// estimate's uncertainty). Cost: 3 * pairs clock reads (vDSO); no heap.
[[nodiscard]] std::int64_t realtime_offset_ns(int pairs, std::int64_t& bracket_ns,
                                              const ClockReaders& clocks = {});

/// Maps SocketCAN kernel receive timestamps (CLOCK_REALTIME) to CLOCK_MONOTONIC with ONE offset
/// that changes only when the realtime clock is stepped. The sample assembler's spans and
/// silences are then exact kernel-timestamp differences, the same view as any other listener
/// on the bus (the host simulator's mirror); re-reading the offset per wake-up instead let a
/// preemption between the two clock reads move frames by milliseconds.
class KernelTimeMapper {
 public:
  KernelTimeMapper() = default;
  explicit KernelTimeMapper(const ClockReaders& clocks) : clocks_(clocks) {}
  /// Estimate the offset now (start-up of the thread that owns the mapper).
  void calibrate();
  /// Call once per wake-up (cheap: re-estimates at most every kRecheckNs and adopts a new
  /// offset only when it is well measured and differs by more than kStepNs: a clock step).
  void recheck(std::int64_t now_monotonic_ns);
  /// CLOCK_MONOTONIC ns of a kernel timestamp.
  [[nodiscard]] std::int64_t to_monotonic(std::int64_t kernel_realtime_ns) const {
    return kernel_realtime_ns - offset_ns_;
  }
  /// The offset in use (CLOCK_REALTIME - CLOCK_MONOTONIC, ns).
  [[nodiscard]] std::int64_t offset_ns() const { return offset_ns_; }
  /// Offsets adopted after the first (realtime clock steps seen).
  [[nodiscard]] std::uint64_t steps() const { return steps_; }

  static constexpr std::int64_t kRecheckNs = 1'000'000'000;  ///< re-estimate period
  static constexpr std::int64_t kStepNs = 1'000'000;         ///< change treated as a step
  static constexpr std::int64_t kMaxBracketNs = 100'000;     ///< trusted estimate's width

 private:
  ClockReaders clocks_{};
  std::int64_t offset_ns_ = 0;
  std::int64_t checked_ns_ = 0;
  std::uint64_t steps_ = 0;
};

}  // namespace stiffis::firmware
