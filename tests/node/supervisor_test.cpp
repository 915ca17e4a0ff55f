// The node's supervision state machine: STATUS per tick with the last answer's state, class,
// sequence and compute time, or stale input; flags since the previous STATUS that went out;
// missed periods; and the lines it writes to the log passed in. Times are the test's: no clock.
#include <gtest/gtest.h>

#include <stiffis/node/supervisor.h>
#include "allocation_counter.h"
#include "fakes.h"

namespace stiffis::node {
namespace {

class Supervision : public ::testing::Test {
 protected:
  SharedState shared;
  SupervisorSetup setup{canproto::ProtocolConfig{}, 2'000'000, 10'000'000};
  fake::RecordingLog log;
  Supervisor supervisor{setup, shared, log};
  fake::RecordingSink sink{64};

  void answered(std::int64_t at_ns, canproto::State state, std::uint8_t sequence) {
    CycleSnapshot s;
    s.state = state;
    s.stability_class = canproto::StabilityClass::kModerate;
    s.sequence = sequence;
    s.compute_time_ns = 12'340;
    s.valid = true;
    shared.snapshot.store(s.pack());
    shared.last_sample_ns.store(at_ns);
  }
};

TEST_F(Supervision, StaleUntilTheFirstSampleThenFreshThenStaleAfterTheTimeout) {
  shared.last_sample_ns.store(0);
  EXPECT_EQ(supervisor.tick(2'000'000, 2'000'000, sink).state, canproto::State::kStaleInput);
  answered(3'000'000, canproto::State::kOk, 17);
  const canproto::StatusMessage fresh = supervisor.tick(4'000'000, 4'000'100, sink);
  EXPECT_EQ(fresh.state, canproto::State::kOk);
  EXPECT_EQ(fresh.sequence, 17);
  EXPECT_EQ(fresh.stability_class, canproto::StabilityClass::kModerate);
  EXPECT_EQ(fresh.compute_time_ns, 12'340u);
  // Exactly at the timeout still fresh; one period later stale.
  EXPECT_EQ(supervisor.tick(13'000'000, 13'000'000, sink).state, canproto::State::kOk);
  EXPECT_EQ(supervisor.tick(15'000'000, 15'000'000, sink).state, canproto::State::kStaleInput);
  EXPECT_EQ(supervisor.counters().stale_events, 2u);  // the start, then this one
  EXPECT_EQ(supervisor.tick(17'000'000, 17'000'000, sink).state, canproto::State::kStaleInput);
  EXPECT_EQ(supervisor.counters().stale_events, 2u);  // one episode, however many STATUS
  EXPECT_EQ(supervisor.counters().stale_ticks, 3u);   // incl. the one before the first sample
  EXPECT_EQ(supervisor.counters().status_sent, 5u);

  // The frames on the wire decode to the same STATUS.
  canproto::StatusMessage decoded;
  ASSERT_EQ(canproto::decode(sink.frames()[1], setup.protocol, decoded),
            canproto::DecodeStatus::kOk);
  EXPECT_EQ(sink.frames()[1].id, 0x191);
  EXPECT_EQ(decoded.state, canproto::State::kOk);
  EXPECT_EQ(decoded.sequence, 17);
  EXPECT_EQ(decoded.compute_time_ns, 12'340u);
}

TEST_F(Supervision, StateOfTheLastSampleIsReported) {
  answered(1'000'000, canproto::State::kSingular, 3);
  EXPECT_EQ(supervisor.tick(2'000'000, 2'000'000, sink).state, canproto::State::kSingular);
  answered(3'000'000, canproto::State::kFault, 4);
  EXPECT_EQ(supervisor.tick(4'000'000, 4'000'000, sink).state, canproto::State::kFault);
}

TEST_F(Supervision, FlagsAreThoseSinceThePreviousStatus) {
  answered(1'000'000, canproto::State::kOk, 1);
  shared.raise(canproto::kFlagCrcError);
  shared.raise(canproto::kFlagRulesReloaded);
  EXPECT_EQ(supervisor.tick(2'000'000, 2'000'000, sink).flags,
            canproto::kFlagCrcError | canproto::kFlagRulesReloaded);
  EXPECT_EQ(supervisor.tick(4'000'000, 4'000'000, sink).flags, 0);
}

// A STATUS the bus refused (link down, queue full) was seen by nobody: its flags go out with the
// next STATUS that is sent, so an outage cannot swallow the events raised during it.
TEST_F(Supervision, FlagsOfARefusedStatusGoOutWithTheNextOne) {
  answered(1'000'000, canproto::State::kOk, 1);
  shared.raise(canproto::kFlagReloadRejected);
  sink.refuse(true);
  EXPECT_EQ(supervisor.tick(2'000'000, 2'000'000, sink).flags, canproto::kFlagReloadRejected);
  shared.raise(canproto::kFlagLinkWasDown);
  sink.refuse(false);
  EXPECT_EQ(supervisor.tick(4'000'000, 4'000'000, sink).flags,
            canproto::kFlagReloadRejected | canproto::kFlagLinkWasDown);
  EXPECT_EQ(supervisor.counters().status_dropped, 1u);
  EXPECT_EQ(supervisor.tick(6'000'000, 6'000'000, sink).flags, 0);
}

TEST_F(Supervision, LateWakeUpSkipsMissedPeriodsAndFlagsAnOverrun) {
  EXPECT_EQ(supervisor.next_deadline(2'000'000, 2'100'000), 4'000'000);
  EXPECT_EQ(supervisor.counters().missed_periods, 0u);
  EXPECT_EQ(shared.pending_flags.load(), 0);
  // Woke for the 4 ms tick only at 9.5 ms: the 6 and 8 ms grid points are gone.
  EXPECT_EQ(supervisor.next_deadline(4'000'000, 9'500'000), 10'000'000);
  EXPECT_EQ(supervisor.counters().missed_periods, 2u);
  EXPECT_NE(shared.pending_flags.load() & canproto::kFlagDeadlineOverrun, 0);
  supervisor.tick(10'000'000, 10'000'250, sink);
  EXPECT_EQ(supervisor.wake_latency().max(), 250u);
}

TEST_F(Supervision, TickAllocatesNothing) {
  answered(1'000'000, canproto::State::kOk, 1);
  test::AllocationScope scope;
  for (int i = 0; i < 60; ++i) {
    (void)supervisor.tick(2'000'000 * i, 2'000'000 * i + 100, sink);
    (void)supervisor.next_deadline(2'000'000 * i, 2'000'000 * i + 100);
  }
  EXPECT_EQ(scope.count(), 0u);
}

TEST_F(Supervision, LogsFreshThenStaleInputOncePerChange) {
  (void)supervisor.tick(2'000'000, 2'000'000, sink);  // stale from the start: nothing new
  EXPECT_EQ(log.count(), 0u);
  answered(3'000'000, canproto::State::kOk, 1);
  (void)supervisor.tick(4'000'000, 4'000'000, sink);
  (void)supervisor.tick(6'000'000, 6'000'000, sink);
  ASSERT_EQ(log.count(), 1u);
  EXPECT_EQ(log.line(0), "input fresh: joint samples arriving");
  (void)supervisor.tick(14'000'000, 14'000'000, sink);  // 11 ms after the sample: stale
  (void)supervisor.tick(16'000'000, 16'000'000, sink);
  ASSERT_EQ(log.count(), 2u);
  EXPECT_EQ(log.line(1), "input stale: no complete joint sample within the timeout");
  EXPECT_EQ(sink.frames().size(), 5u);
}

TEST_F(Supervision, LogsMissedPeriodsAtMostOncePerSecond) {
  // Woke 5 ms after a tick's grid point at a 2 ms period: the points at +2 and +4 ms are gone.
  EXPECT_EQ(supervisor.next_deadline(1'000'000'000, 1'005'000'000), 1'006'000'000);
  ASSERT_EQ(log.count(), 1u);
  EXPECT_EQ(log.line(0), "warning: supervision missed 2 period(s) (total 2)");
  (void)supervisor.next_deadline(1'006'000'000, 1'009'000'000);  // one more, 4 ms later
  EXPECT_EQ(log.count(), 1u);
  (void)supervisor.next_deadline(2'100'000'000, 2'200'000'000);  // 50 more, a second later
  EXPECT_EQ(supervisor.counters().missed_periods, 53u);
  ASSERT_EQ(log.count(), 2u);
  EXPECT_EQ(log.line(1), "warning: supervision missed 51 period(s) (total 53)");
  (void)supervisor.next_deadline(2'202'000'000, 2'203'000'000);  // on time: nothing to say
  EXPECT_EQ(log.count(), 2u);
}

}  // namespace
}  // namespace stiffis::node
