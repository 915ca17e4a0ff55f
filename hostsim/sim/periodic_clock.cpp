#include "sim/periodic_clock.h"

#include <cerrno>

namespace stiffis::hostsim {
namespace {

void sleep_until_ns(std::int64_t deadline_ns) {
  const timespec ts = firmware::to_timespec(deadline_ns);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace

PeriodicClock::PeriodicClock(std::int64_t period_ns)
    : period_ns_(period_ns), next_ns_(monotonic_ns() + period_ns) {}

std::int64_t PeriodicClock::wait() {
  sleep_until_ns(next_ns_);
  const std::int64_t late_ns = monotonic_ns() - next_ns_;
  if (late_ns > period_ns_) ++overruns_;
  next_ns_ += period_ns_;
  return late_ns > 0 ? late_ns : 0;
}

void PeriodicClock::restart() {
  next_ns_ = monotonic_ns() + period_ns_;
}

void sleep_for_ns(std::int64_t duration_ns) {
  sleep_until_ns(monotonic_ns() + duration_ns);
}

}  // namespace stiffis::hostsim
