#include "loop/supervisor.h"

#include <stiffis/canproto/messages.h>

namespace stiffis::firmware {

Supervisor::Supervisor(const SupervisorSetup& setup, SharedState& shared)
    : setup_(setup), shared_(shared) {}

canproto::StatusMessage Supervisor::tick(std::int64_t scheduled_ns, std::int64_t now_ns,
                                         FrameSink& sink) {
  ++counters_.ticks;
  wake_ns_.record(now_ns > scheduled_ns ? static_cast<std::uint64_t>(now_ns - scheduled_ns) : 0);

  const std::int64_t last_sample_ns = shared_.last_sample_ns.load(std::memory_order_acquire);
  const CycleSnapshot snapshot =
      CycleSnapshot::unpack(shared_.snapshot.load(std::memory_order_relaxed));
  // Until the first sample the input counts as stale: nothing has been answered yet.
  const bool stale = !snapshot.valid || now_ns - last_sample_ns > setup_.stale_timeout_ns;
  if (stale && !was_stale_) ++counters_.stale_events;
  was_stale_ = stale;

  canproto::StatusMessage status;
  status.state = stale ? canproto::State::kStaleInput : snapshot.state;
  status.stability_class = snapshot.stability_class;
  status.sequence = snapshot.sequence;
  status.compute_time_ns = snapshot.compute_time_ns;
  status.flags = static_cast<std::uint8_t>(
      shared_.pending_flags.exchange(0, std::memory_order_relaxed) & canproto::kStatusFlagMask);
  if (stale) ++counters_.stale_ticks;

  canproto::Frame frame;
  (void)canproto::encode(status, setup_.protocol, frame);  // fields are in range by construction
  if (sink.send({&frame, 1}) == 1) {
    ++counters_.status_sent;
  } else {
    ++counters_.status_dropped;
    // Nobody saw these events yet (e.g. the link is down): the next STATUS carries them.
    shared_.raise(status.flags);
  }
  return status;
}

std::int64_t Supervisor::next_deadline(std::int64_t scheduled_ns, std::int64_t now_ns) {
  std::int64_t next = scheduled_ns + setup_.period_ns;
  if (now_ns >= next) {
    const std::int64_t missed = (now_ns - next) / setup_.period_ns + 1;
    counters_.missed_periods += static_cast<std::uint64_t>(missed);
    next += missed * setup_.period_ns;
    shared_.raise(canproto::kFlagDeadlineOverrun);
  }
  return next;
}

}  // namespace stiffis::firmware
