#include <stiffis/node/supervisor.h>

#include <cstdio>

namespace stiffis::node {
namespace {
// A board that cannot keep the period would otherwise flood the log.
constexpr std::int64_t kMissedLogIntervalNs = 1'000'000'000;
}  // namespace

Supervisor::Supervisor(const SupervisorSetup& setup, SharedState& shared, Log& log)
    : setup_(setup), shared_(shared), log_(log) {}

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
  log_input_change(stale);
  return status;
}

void Supervisor::log_input_change(bool stale) {
  if (stale != logged_stale_ && (logged_fresh_ || !stale)) {
    log_.write(stale ? "input stale: no complete joint sample within the timeout"
                     : "input fresh: joint samples arriving");
    logged_fresh_ = true;
  }
  logged_stale_ = stale;
}

std::int64_t Supervisor::next_deadline(std::int64_t scheduled_ns, std::int64_t now_ns) {
  std::int64_t next = scheduled_ns + setup_.period_ns;
  if (now_ns >= next) {
    const std::int64_t missed = (now_ns - next) / setup_.period_ns + 1;
    counters_.missed_periods += static_cast<std::uint64_t>(missed);
    next += missed * setup_.period_ns;
    shared_.raise(canproto::kFlagDeadlineOverrun);
  }
  log_missed_periods(now_ns);
  return next;
}

void Supervisor::log_missed_periods(std::int64_t now_ns) {
  const std::uint64_t missed = counters_.missed_periods;
  if (missed == missed_logged_ || now_ns - missed_logged_ns_ < kMissedLogIntervalNs) return;
  missed_logged_ns_ = now_ns;
  char line[96];
  std::snprintf(line, sizeof line, "warning: supervision missed %llu period(s) (total %llu)",
                static_cast<unsigned long long>(missed - missed_logged_),
                static_cast<unsigned long long>(missed));
  log_.write(line);
  missed_logged_ = missed;
}

}  // namespace stiffis::node
