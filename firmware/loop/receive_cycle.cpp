#include "loop/receive_cycle.h"

#include <time.h>

#include <array>

namespace stiffis::firmware {

std::int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

std::int64_t realtime_ns() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

std::int64_t realtime_offset_ns(int pairs, std::int64_t& bracket_ns, const ClockReaders& clocks) {
  std::int64_t best_offset = 0;
  std::int64_t best_width = -1;
  for (int i = 0; i < pairs; ++i) {
    const std::int64_t before = clocks.monotonic();
    const std::int64_t real = clocks.realtime();
    const std::int64_t after = clocks.monotonic();
    const std::int64_t width = after - before;
    if (best_width < 0 || width < best_width) {
      best_width = width;
      best_offset = real - (before + width / 2);
    }
  }
  bracket_ns = best_width < 0 ? 0 : best_width;
  return best_offset;
}

void KernelTimeMapper::calibrate() {
  std::int64_t bracket_ns = 0;
  offset_ns_ = realtime_offset_ns(16, bracket_ns, clocks_);
  checked_ns_ = clocks_.monotonic();
}

void KernelTimeMapper::recheck(std::int64_t now_monotonic_ns) {
  if (now_monotonic_ns - checked_ns_ < kRecheckNs) return;
  checked_ns_ = now_monotonic_ns;
  std::int64_t bracket_ns = 0;
  const std::int64_t offset = realtime_offset_ns(4, bracket_ns, clocks_);
  if (bracket_ns > kMaxBracketNs) return;  // preempted in every pair: try again next time
  const std::int64_t change = offset > offset_ns_ ? offset - offset_ns_ : offset_ns_ - offset;
  if (change > kStepNs) {
    offset_ns_ = offset;
    ++steps_;
  }
}

namespace {
std::uint64_t non_negative(std::int64_t ns) {
  return ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
}
}  // namespace

ReceiveCycle::ReceiveCycle(const ReceiveSetup& setup, RuleExchange& rules, SharedState& shared)
    : setup_(setup), rules_(rules), shared_(shared) {
  assembler_.configure(setup.assembler);
  bool changed = false;
  active_ = rules_.adopt(changed);
}

void ReceiveCycle::begin_wakeup() {
  ++counters_.wakeups;
  bool changed = false;
  active_ = rules_.adopt(changed);
  if (changed) {
    ++counters_.rules_adopted;
    shared_.raise(canproto::kFlagRulesReloaded);
  }
}

void ReceiveCycle::record_wake_latency(std::int64_t latency_ns) {
  wake_ns_.record(non_negative(latency_ns));
}

void ReceiveCycle::on_frame(const canproto::Frame& frame, std::int64_t rx_ns, FrameSink& sink) {
  ++counters_.frames;
  const canproto::PushResult pushed = assembler_.push(frame, rx_ns, sample_);
  std::uint8_t flags = 0;
  if (pushed.decode == canproto::DecodeStatus::kBadCrc) flags |= canproto::kFlagCrcError;
  if ((pushed.events & (canproto::kEventGap | canproto::kEventIncomplete)) != 0) {
    flags |= canproto::kFlagSequenceGap;
  }
  if (pushed.status == canproto::AssembleStatus::kForeign) flags |= canproto::kFlagForeignSender;
  if (flags != 0) shared_.raise(flags);
  if (pushed.status == canproto::AssembleStatus::kSampleReady) answer(sample_, sink);
}

void ReceiveCycle::answer(const canproto::JointSample& sample, FrameSink& sink) {
  const std::int64_t start_ns = monotonic_ns();
  ++counters_.samples;
  const cycle::CycleStatus status =
      cycle::process(*setup_.model, *active_, workspace_, sample, assembler_.force_n(),
                     assembler_.damping_ratio(), result_);
  std::int64_t queued_ns = start_ns;
  if (status == cycle::CycleStatus::kPublished) {
    if ((cycle::encode(result_, setup_.assembler.protocol, frames_) &
         (canproto::kEncodeClamped | canproto::kEncodeNotFinite)) != 0) {
      ++counters_.output_saturated;
    }
    // Both in one call: on a bus the pair leaves back to back, and a loop pays one syscall.
    const std::array<canproto::Frame, 2> answer{frames_.result, frames_.indices};
    const std::size_t queued = sink.send(answer);
    if (queued >= 1) ++counters_.results_sent;
    if (queued >= 2) ++counters_.indices_sent;
    counters_.send_dropped += answer.size() - queued;
    queued_ns = monotonic_ns();
    answer_ns_.record(non_negative(queued_ns - sample.last_frame_ns));
  } else {
    ++counters_.not_published;
    queued_ns = monotonic_ns();
  }
  const std::int64_t compute_ns = queued_ns - start_ns;
  compute_ns_.record(non_negative(compute_ns));

  std::uint8_t flags = result_.status_flags;
  if (compute_ns > setup_.deadline_ns) {
    ++counters_.deadline_overruns;
    flags |= canproto::kFlagDeadlineOverrun;
  }
  if (flags != 0) shared_.raise(flags);

  CycleSnapshot snapshot;
  snapshot.state = result_.state;
  snapshot.stability_class = result_.stability_class;
  snapshot.sequence = result_.sequence;
  snapshot.compute_time_ns =
      compute_ns > 0xFFFFFFFF ? 0xFFFFFFFFu : static_cast<std::uint32_t>(non_negative(compute_ns));
  snapshot.valid = true;
  shared_.snapshot.store(snapshot.pack(), std::memory_order_relaxed);
  shared_.last_sample_ns.store(start_ns, std::memory_order_release);
}

}  // namespace stiffis::firmware
