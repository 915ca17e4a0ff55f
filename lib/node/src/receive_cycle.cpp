#include <stiffis/node/receive_cycle.h>

#include <array>

namespace stiffis::node {

namespace {
std::uint64_t non_negative(std::int64_t ns) {
  return ns > 0 ? static_cast<std::uint64_t>(ns) : 0;
}
}  // namespace

ReceiveCycle::ReceiveCycle(const ReceiveSetup& setup, RuleSource& rules, SharedState& shared,
                           Clock& clock)
    : setup_(setup), rules_(rules), shared_(shared), clock_(clock) {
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
  const PushResult pushed = assembler_.push(frame, rx_ns, sample_);
  std::uint8_t flags = 0;
  if (pushed.decode == canproto::DecodeStatus::kBadCrc) flags |= canproto::kFlagCrcError;
  if ((pushed.events & (kEventGap | kEventIncomplete)) != 0) {
    flags |= canproto::kFlagSequenceGap;
  }
  if (pushed.status == AssembleStatus::kForeign) flags |= canproto::kFlagForeignSender;
  if (flags != 0) shared_.raise(flags);
  if (pushed.status == AssembleStatus::kSampleReady) answer(sample_, sink);
}

void ReceiveCycle::answer(const JointSample& sample, FrameSink& sink) {
  const std::int64_t start_ns = clock_.now_ns();
  ++counters_.samples;
  std::uint8_t encode_flags = 0;
  const cycle::CycleStatus status = answer_sample(
      *setup_.model, *active_, workspace_, sample, assembler_.force_n(), assembler_.damping_ratio(),
      setup_.assembler.protocol, result_, frames_, encode_flags);
  std::int64_t queued_ns = start_ns;
  if (status == cycle::CycleStatus::kPublished) {
    if ((encode_flags & (canproto::kEncodeClamped | canproto::kEncodeNotFinite)) != 0) {
      ++counters_.output_saturated;
    }
    // Both in one call: on a bus the pair leaves back to back, and a loop pays one syscall.
    const std::array<canproto::Frame, 2> answer{frames_.result, frames_.indices};
    const std::size_t queued = sink.send(answer);
    if (queued >= 1) ++counters_.results_sent;
    if (queued >= 2) ++counters_.indices_sent;
    counters_.send_dropped += answer.size() - queued;
    queued_ns = clock_.now_ns();
    answer_ns_.record(non_negative(queued_ns - sample.last_frame_ns));
    // After the answer, so that the search never delays RESULT; inside the compute time, so
    // that the deadline judges the whole cycle.
    canproto::Frame advice;
    const AdviceStatus advised = advise_sample(setup_.advice, workspace_, sample,
                                               setup_.assembler.protocol, advice_, advice);
    if (advised == AdviceStatus::kReady) {
      if (sink.send(std::span<const canproto::Frame>(&advice, 1)) == 1) {
        ++counters_.advice_sent;
      } else {
        ++counters_.advice_dropped;
      }
    }
    if (advised != AdviceStatus::kOff && advised != AdviceStatus::kNotDue) {
      queued_ns = clock_.now_ns();  // a search ran, sent or not
    }
  } else {
    ++counters_.not_published;
    queued_ns = clock_.now_ns();
  }
  const std::int64_t compute_ns = queued_ns - start_ns;
  compute_ns_.record(non_negative(compute_ns));

  std::uint8_t flags = status_flags(result_);
  if (compute_ns > setup_.deadline_ns) {
    ++counters_.deadline_overruns;
    flags |= canproto::kFlagDeadlineOverrun;
  }
  if (flags != 0) shared_.raise(flags);

  CycleSnapshot snapshot;
  snapshot.state = to_wire(result_.state);
  snapshot.stability_class = to_wire(result_.stability_class);
  snapshot.sequence = sample.sequence;
  snapshot.compute_time_ns =
      compute_ns > 0xFFFFFFFF ? 0xFFFFFFFFu : static_cast<std::uint32_t>(non_negative(compute_ns));
  snapshot.valid = true;
  shared_.snapshot.store(snapshot.pack(), std::memory_order_relaxed);
  shared_.last_sample_ns.store(start_ns, std::memory_order_release);
}

}  // namespace stiffis::node
