#pragma once
// The node's receive cycle: each received frame goes decode -> assemble -> (on a complete
// sample) pipeline -> encode -> send, in the same call. The driver around it (a thread on a
// socket, an interrupt on a microcontroller) passes in the frames with their receive times, the
// clock, the rule source and the frame sink; the cycle itself makes no OS call.
//
//   ReceiveCycle cycle(setup, rules, shared, clock);  // start-up
//   ...per wake-up:  cycle.begin_wakeup();            // adopts a hot-reloaded rule set
//   ...per frame:    cycle.on_frame(frame, rx_ns, sink);
//
// Units: times in ns on the clock passed in (rx_ns must be on the same clock).
// Cost per frame: one assembler push (O(1)); per complete sample additionally one pipeline run
// (see cycle::process), two encodes, one send of RESULT + INDICES together and two clock reads;
// with ADVICE enabled, on each scheduled sample one tool-axis search (see advice.h), one more
// encode, one more send and one more clock read. The compute time (and so the deadline) runs
// from the sample's completion to its last frame queued: the search is part of the cycle.
// Memory: no heap; a ReceiveCycle is a large fixed-size object (three latency histograms and a
// cycle::Workspace): keep it static or allocate it at start-up. No locks, no blocking (the sink
// must not block either). Errors: bad frames, refused sends, unpublishable samples and late
// answers are counted and flagged in SharedState, never returned. Re-entrancy: one thread owns
// a ReceiveCycle; SharedState is its only link to other threads (atomics).

#include <cstddef>
#include <cstdint>
#include <span>

#include <stiffis/canproto/frame.h>
#include <stiffis/cycle/latency_histogram.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/node/advice.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/clock.h>
#include <stiffis/node/frame_sink.h>
#include <stiffis/node/rule_source.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/node/shared_state.h>

namespace stiffis::node {

/// Set-up of a ReceiveCycle (copied).
struct ReceiveSetup {
  const cycle::Model* model = nullptr;   ///< prepared pipeline model (outlives the cycle)
  AssemblerConfig assembler{};           ///< protocol, defaults, span and resync times
  std::int64_t deadline_ns = 1'000'000;  ///< compute time above this raises a deadline overrun
  AdviceSetup advice{};                  ///< the posture hint (off by default)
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
  std::uint64_t advice_sent = 0;        ///< ADVICE frames queued
  std::uint64_t advice_dropped = 0;     ///< ADVICE frames the sink refused
};

class ReceiveCycle {
 public:
  /// `rules`, `shared` and `clock` must outlive the cycle; the first rule set is adopted here.
  ReceiveCycle(const ReceiveSetup& setup, RuleSource& rules, SharedState& shared, Clock& clock);

  /// Call at the top of every wake-up, before any on_frame(): takes a newly published rule set
  /// (between samples, never inside one) and raises the "rules reloaded" flag when it did.
  void begin_wakeup();

  /// Handle one received frame; `rx_ns` is its receive time on the cycle's clock.
  void on_frame(const canproto::Frame& frame, std::int64_t rx_ns, FrameSink& sink);

  /// Record a wake-up latency: first frame's kernel receive time to the thread running (ns).
  void record_wake_latency(std::int64_t latency_ns);

  [[nodiscard]] const ReceiveCounters& counters() const { return counters_; }  ///< own counters
  /// Decode/assembly counters (bad CRC, DLC, gaps, duplicates, ...).
  [[nodiscard]] const AssemblerCounters& assembler_counters() const {
    return assembler_.counters();
  }
  /// Pipeline counters (singular, no rule fired, clamped, rejected, ...).
  [[nodiscard]] const cycle::Counters& pipeline_counters() const { return workspace_.counters; }
  /// The advice path's counters and last good advice (advice.h).
  [[nodiscard]] const AdviceWorkspace& advice() const { return advice_; }
  /// Sample complete -> its last frame (RESULT and INDICES, or ADVICE after them) queued (ns).
  [[nodiscard]] const cycle::LatencyHistogram& compute_time() const { return compute_ns_; }
  /// Kernel receive time of the first frame of a wake-up -> thread running (ns).
  [[nodiscard]] const cycle::LatencyHistogram& wake_latency() const { return wake_ns_; }
  /// Kernel receive time of a sample's completing frame -> RESULT queued (ns).
  [[nodiscard]] const cycle::LatencyHistogram& answer_latency() const { return answer_ns_; }
  /// The last result computed (for tests and diagnostics).
  [[nodiscard]] const cycle::Result& last_result() const { return result_; }
  /// The sequence counter of the sample last_result() answers.
  [[nodiscard]] std::uint8_t last_sequence() const { return sample_.sequence; }
  /// The latched force and damping in use.
  [[nodiscard]] const SampleAssembler& assembler() const { return assembler_; }

 private:
  void answer(const JointSample& sample, FrameSink& sink);

  ReceiveSetup setup_;
  RuleSource& rules_;
  SharedState& shared_;
  Clock& clock_;
  cycle::PreparedRules* active_ = nullptr;
  SampleAssembler assembler_;
  cycle::Workspace workspace_;
  AdviceWorkspace advice_;
  cycle::Result result_;
  ResultFrames frames_;
  JointSample sample_;
  ReceiveCounters counters_;
  cycle::LatencyHistogram compute_ns_;
  cycle::LatencyHistogram wake_ns_;
  cycle::LatencyHistogram answer_ns_;
};

}  // namespace stiffis::node
