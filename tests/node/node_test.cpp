// The node driven as its driver drives it, with the interfaces faked: a clock the test steps, a
// sink that records every frame, a log that records every line and a fixed rule source. The
// receive cycle answers a complete sample with exactly answer_sample()'s frames, measures its
// compute time on the clock passed in (so a deadline overrun is exact, not a race), and the
// supervision reports stale / fresh input and missed periods through the log. No OS clock and
// no heap inside.
#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <vector>

#include <stiffis/canproto/messages.h>
#include <stiffis/node/receive_cycle.h>
#include "allocation_counter.h"
#include "fakes.h"
#include "node_fixture.h"

namespace stiffis::node {
namespace {

using fake::FakeClock;
using fake::FixedRules;
using fake::joints_frames;
using fake::kPosture;
using fake::RecordingSink;

class Node : public ::testing::Test, public fake::NodeFixture {
 protected:
  ReceiveSetup setup() const {
    ReceiveSetup s;
    s.model = model.get();
    s.deadline_ns = 500'000;
    return s;
  }
  FakeClock clock;
  RecordingSink sink{64};
  SharedState shared;
  FixedRules source{*rules};
};

TEST_F(Node, ACompleteSampleIsAnsweredWithTheNodesOwnFrames) {
  auto cycle = std::make_unique<ReceiveCycle>(setup(), source, shared, clock);
  cycle->begin_wakeup();
  clock.step_ns = 40'000;
  const auto frames = joints_frames(kPosture, 5);
  for (const canproto::Frame& f : frames) cycle->on_frame(f, 2'000'000'000, sink);

  ASSERT_EQ(sink.frames().size(), 2u);
  auto ws = std::make_unique<cycle::Workspace>();
  JointSample sample;
  for (std::size_t j = 0; j < 6; ++j) sample.q_rad[j] = kPosture[j];
  sample.sequence = 5;
  // What the wire carries is 1 urad quantized: answer the angles as decoded.
  auto assembler = std::make_unique<SampleAssembler>();
  for (const canproto::Frame& f : frames) (void)assembler->push(f, 0, sample);
  cycle::Result expected;
  ResultFrames want;
  std::uint8_t flags = 0;
  ASSERT_EQ(answer_sample(*model, *rules, *ws, sample, {0.0, -50.0, 0.0}, 0.05,
                          canproto::ProtocolConfig{}, expected, want, flags),
            cycle::CycleStatus::kPublished);
  EXPECT_EQ(sink.frames()[0], want.result);
  EXPECT_EQ(sink.frames()[1], want.indices);
  EXPECT_EQ(cycle->last_sequence(), 5);
  EXPECT_EQ(cycle->counters().results_sent, 1u);
  EXPECT_EQ(cycle->counters().indices_sent, 1u);

  // Compute time is the fake clock's step between the cycle's two reads: exact.
  EXPECT_EQ(clock.reads, 2);
  EXPECT_EQ(cycle->compute_time().count(), 1u);
  EXPECT_EQ(cycle->compute_time().max(), 40'000u);
  EXPECT_EQ(cycle->counters().deadline_overruns, 0u);
  // The sample time the supervision judges staleness by is the clock's, not the frame's.
  EXPECT_EQ(shared.last_sample_ns.load(), 1'000'000'000);
  const CycleSnapshot snapshot = CycleSnapshot::unpack(shared.snapshot.load());
  EXPECT_TRUE(snapshot.valid);
  EXPECT_EQ(snapshot.sequence, 5);
  EXPECT_EQ(snapshot.compute_time_ns, 40'000u);
}

TEST_F(Node, AComputeTimeAboveTheDeadlineOnTheClockPassedInIsAnOverrun) {
  auto cycle = std::make_unique<ReceiveCycle>(setup(), source, shared, clock);
  cycle->begin_wakeup();
  clock.step_ns = 500'001;  // 1 ns above the deadline
  for (const canproto::Frame& f : joints_frames(kPosture, 1)) cycle->on_frame(f, 0, sink);
  EXPECT_EQ(cycle->counters().deadline_overruns, 1u);
  EXPECT_NE(shared.pending_flags.load() & canproto::kFlagDeadlineOverrun, 0);
  // readme-tests: node 500,000
  clock.step_ns = 500'000;  // at the deadline: not above it
  shared.pending_flags.store(0);
  for (const canproto::Frame& f : joints_frames(kPosture, 2)) cycle->on_frame(f, 0, sink);
  EXPECT_EQ(cycle->counters().deadline_overruns, 1u);
  EXPECT_EQ(shared.pending_flags.load() & canproto::kFlagDeadlineOverrun, 0);
}

TEST_F(Node, ARefusedSendIsCountedPerFrame) {
  auto cycle = std::make_unique<ReceiveCycle>(setup(), source, shared, clock);
  cycle->begin_wakeup();
  RecordingSink one{1};  // RESULT goes, INDICES is refused
  for (const canproto::Frame& f : joints_frames(kPosture, 3)) cycle->on_frame(f, 0, one);
  EXPECT_EQ(cycle->counters().results_sent, 1u);
  EXPECT_EQ(cycle->counters().indices_sent, 0u);
  EXPECT_EQ(cycle->counters().send_dropped, 1u);
}

// Also with ADVICE (the tool-axis search and its frame after the answer): on every sample; in the
// sanitizer build, where a search costs about 25 ms, on every 25th (it looks for memory errors;
// only the release build counts malloc, see allocation_counter.h).
#ifdef STIFFIS_SANITIZED
constexpr std::uint32_t kAdviceEvery = 25;
#else
constexpr std::uint32_t kAdviceEvery = 1;
#endif

TEST_F(Node, ReceiveCycleAllocatesNothingOnAFakeClock) {
  for (const bool advice : {false, true}) {
    SCOPED_TRACE(advice ? "ADVICE on" : "ADVICE off");
    ReceiveSetup s = setup();
    s.advice.enabled = advice;
    s.advice.every_n_cycles = kAdviceEvery;
    auto cycle = std::make_unique<ReceiveCycle>(s, source, shared, clock);
    std::vector<std::array<canproto::Frame, 3>> samples;
    // readme-tests: node 1,000
    for (int i = 0; i < 1000; ++i) {
      std::array<double, 6> q = kPosture;
      q[0] += 0.001 * i;
      samples.push_back(joints_frames(q, static_cast<std::uint8_t>(i)));
    }
    clock.step_ns = 10'000;
    std::int64_t rx_ns = 0;
    test::AllocationScope scope;
    for (const auto& frames : samples) {
      cycle->begin_wakeup();
      for (const canproto::Frame& f : frames) {
        rx_ns += 100'000;
        cycle->on_frame(f, rx_ns, sink);
      }
      sink.frames().clear();
    }
    EXPECT_EQ(scope.count(), 0u);  // readme-tests: node 0
    EXPECT_EQ(cycle->counters().samples, 1000u);
    EXPECT_EQ(cycle->counters().results_sent, 1000u);
    EXPECT_EQ(cycle->counters().advice_sent,
              advice ? (1000u + kAdviceEvery - 1) / kAdviceEvery : 0u);
  }
}

}  // namespace
}  // namespace stiffis::node
