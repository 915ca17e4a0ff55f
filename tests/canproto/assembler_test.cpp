// SampleAssembler: the sequence rules of sample_assembler.h, case by case, with the counters
// checked exactly (the host simulator's fault-injection comparison relies on these numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include "allocation_counter.h"
#include "canproto/crc8.h"
#include "canproto/messages.h"
#include "canproto/sample_assembler.h"

namespace stiffis::canproto {
namespace {

constexpr std::int64_t kMs = 1'000'000;

// Joint q_k of sample `seq` is seq * 0.001 + k * 0.1 rad, so every value names its sample.
double joint_value(int seq, int k) {
  return seq * 0.001 + k * 0.1;
}

Frame joints(int seq, int part) {
  JointsMessage m;
  m.pair = static_cast<JointPair>(part);
  m.q_rad = {joint_value(seq, 2 * part), joint_value(seq, 2 * part + 1)};
  m.sequence = static_cast<std::uint8_t>(seq);
  Frame f;
  EXPECT_EQ(encode(m, ProtocolConfig{}, f), 0);
  return f;
}

AssemblerCounters zero() {
  return {};
}

class Assembler : public ::testing::Test {
 protected:
  // Push with a clock that advances 10 us per frame unless told otherwise.
  PushResult push(const Frame& f) { return push_at(f, now_ += 10'000); }
  PushResult push_at(const Frame& f, std::int64_t t) {
    now_ = t;
    return assembler_.push(f, t, sample_);
  }
  // Push all three parts of `seq` in order; returns the status of the last push.
  AssembleStatus push_sample(int seq) {
    (void)push(joints(seq, 0));
    (void)push(joints(seq, 1));
    return push(joints(seq, 2)).status;
  }
  void expect_sample(int seq) {
    EXPECT_EQ(sample_.sequence, static_cast<std::uint8_t>(seq));
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_NEAR(sample_.q_rad[k], joint_value(seq % 256, static_cast<int>(k)), 1e-9);
    }
  }
  const AssemblerCounters& c() const { return assembler_.counters(); }

  SampleAssembler assembler_;
  JointSample sample_;
  std::int64_t now_ = 1'000 * kMs;
};

TEST_F(Assembler, CompleteSampleInAnyOrderCountsNothingElse) {
  std::array<int, 3> order{0, 1, 2};
  int seq = 0;
  do {
    EXPECT_EQ(push(joints(seq, order[0])).status, AssembleStatus::kPartStored);
    EXPECT_EQ(push(joints(seq, order[1])).status, AssembleStatus::kPartStored);
    const std::int64_t t_last = now_ + 10'000;
    EXPECT_EQ(push(joints(seq, order[2])).status, AssembleStatus::kSampleReady);
    expect_sample(seq);
    EXPECT_EQ(sample_.last_frame_ns, t_last);
    EXPECT_EQ(sample_.first_frame_ns, t_last - 20'000);
    ++seq;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(c().samples_complete, 6u);
  EXPECT_EQ(c().frames_accepted, 18u);
  EXPECT_EQ(c().resyncs, 1u);  // the very first frame
  EXPECT_EQ(c().sequence_gaps + c().duplicates + c().out_of_order + c().incomplete_samples, 0u);
}

TEST_F(Assembler, FirstFrameIsAResyncNotAGap) {
  const PushResult r = push(joints(77, 1));
  EXPECT_EQ(r.status, AssembleStatus::kPartStored);
  EXPECT_EQ(r.events, kEventResync);
  EXPECT_EQ(c().sequence_gaps, 0u);
}

TEST_F(Assembler, WholeSampleLostIsOneGap) {
  ASSERT_EQ(push_sample(10), AssembleStatus::kSampleReady);
  const PushResult r = push(joints(12, 0));
  EXPECT_EQ(r.events, kEventGap);
  (void)push(joints(12, 1));
  EXPECT_EQ(push(joints(12, 2)).status, AssembleStatus::kSampleReady);
  expect_sample(12);
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().samples_missed, 1u);
  EXPECT_EQ(c().incomplete_samples, 0u);
  ASSERT_EQ(push_sample(22), AssembleStatus::kSampleReady);  // 9 lost
  EXPECT_EQ(c().sequence_gaps, 2u);
  EXPECT_EQ(c().samples_missed, 10u);
}

TEST_F(Assembler, OneFrameLostIsOneIncompleteAndNoGap) {
  ASSERT_EQ(push_sample(1), AssembleStatus::kSampleReady);
  (void)push(joints(2, 0));
  (void)push(joints(2, 2));  // part 1 of sample 2 lost
  const PushResult r = push(joints(3, 0));
  EXPECT_EQ(r.status, AssembleStatus::kPartStored);
  EXPECT_EQ(r.events, kEventIncomplete);
  (void)push(joints(3, 1));
  EXPECT_EQ(push(joints(3, 2)).status, AssembleStatus::kSampleReady);
  expect_sample(3);
  EXPECT_EQ(c().incomplete_samples, 1u);
  EXPECT_EQ(c().sequence_gaps, 0u);
  EXPECT_EQ(c().samples_complete, 2u);
}

TEST_F(Assembler, DuplicatesWithinAndAfterASampleAreIgnoredFirstCopyWins) {
  (void)push(joints(5, 0));
  Frame altered = joints(6, 0);  // same part, same counter, different value
  altered.data[0] = static_cast<std::uint8_t>(altered.data[0] + 1);
  altered.data[6] = 5;
  seal(altered, 5);
  EXPECT_EQ(push(altered).status, AssembleStatus::kDuplicate);
  (void)push(joints(5, 1));
  EXPECT_EQ(push(joints(5, 2)).status, AssembleStatus::kSampleReady);
  expect_sample(5);  // values of the first copy
  EXPECT_EQ(push(joints(5, 2)).status, AssembleStatus::kDuplicate);
  EXPECT_EQ(push(joints(5, 0)).status, AssembleStatus::kDuplicate);
  EXPECT_EQ(c().duplicates, 3u);
  EXPECT_EQ(c().samples_complete, 1u);
  ASSERT_EQ(push_sample(6), AssembleStatus::kSampleReady);
  EXPECT_EQ(c().sequence_gaps + c().incomplete_samples + c().out_of_order, 0u);
}

TEST_F(Assembler, LateFrameAfterNextSampleStartedIsIncompletePlusOutOfOrder) {
  ASSERT_EQ(push_sample(40), AssembleStatus::kSampleReady);
  (void)push(joints(41, 0));
  (void)push(joints(41, 1));
  EXPECT_EQ(push(joints(42, 0)).events, kEventIncomplete);             // 41 dropped
  EXPECT_EQ(push(joints(41, 2)).status, AssembleStatus::kOutOfOrder);  // the late frame
  (void)push(joints(42, 1));
  EXPECT_EQ(push(joints(42, 2)).status, AssembleStatus::kSampleReady);
  expect_sample(42);
  EXPECT_EQ(c().incomplete_samples, 1u);
  EXPECT_EQ(c().out_of_order, 1u);
  EXPECT_EQ(c().sequence_gaps, 0u);
  EXPECT_EQ(c().samples_complete, 2u);
}

TEST_F(Assembler, MixedCountersNeverMakeASample) {
  // Parts of 7 and 8 interleaved: 7/0, 8/1, 7/2, 8/0, 7/1, 8/2. Only sample 8 may come out,
  // and only with sample 8's values.
  int ready = 0;
  for (const auto& [seq, part] :
       std::vector<std::pair<int, int>>{{7, 0}, {8, 1}, {7, 2}, {8, 0}, {7, 1}, {8, 2}}) {
    if (push(joints(seq, part)).status == AssembleStatus::kSampleReady) {
      ++ready;
      expect_sample(8);
    }
  }
  EXPECT_EQ(ready, 1);
  EXPECT_EQ(c().incomplete_samples, 1u);
  EXPECT_EQ(c().out_of_order, 2u);
}

TEST_F(Assembler, WrapFrom255To0IsContinuous) {
  for (int seq = 250; seq < 262; ++seq)
    ASSERT_EQ(push_sample(seq % 256), AssembleStatus::kSampleReady);
  EXPECT_EQ(c().samples_complete, 12u);
  EXPECT_EQ(c().sequence_gaps + c().out_of_order + c().duplicates + c().incomplete_samples, 0u);
}

TEST_F(Assembler, GapAcrossTheWrap) {
  ASSERT_EQ(push_sample(254), AssembleStatus::kSampleReady);
  ASSERT_EQ(push_sample(1), AssembleStatus::kSampleReady);  // 255, 0 lost
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().samples_missed, 2u);
  EXPECT_EQ(push(joints(255, 0)).status, AssembleStatus::kOutOfOrder);  // older, across wrap
}

TEST_F(Assembler, HalfRangeDecidesAheadOrBehind) {
  ASSERT_EQ(push_sample(10), AssembleStatus::kSampleReady);
  EXPECT_EQ(push(joints(10 + 128, 0)).status, AssembleStatus::kOutOfOrder);  // d = 128: behind
  EXPECT_EQ(c().out_of_order, 1u);
  ASSERT_EQ(push_sample(10 + 127), AssembleStatus::kSampleReady);  // d = 127: ahead
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().samples_missed, 126u);
}

TEST_F(Assembler, SampleSpreadOverMoreThanTheSpanIsDropped) {
  (void)push_at(joints(3, 0), now_);
  (void)push_at(joints(3, 1), now_ + 500'000);
  const PushResult r = push_at(joints(3, 2), now_ + 600'000);  // 1.1 ms after the first
  EXPECT_EQ(r.status, AssembleStatus::kOutOfOrder);
  EXPECT_EQ(r.events, kEventIncomplete);
  EXPECT_EQ(c().incomplete_samples, 1u);
  EXPECT_EQ(c().samples_complete, 0u);
  ASSERT_EQ(push_sample(4), AssembleStatus::kSampleReady);  // next sample is normal
  EXPECT_EQ(c().sequence_gaps, 0u);
}

TEST_F(Assembler, SilenceResynchronises) {
  ASSERT_EQ(push_sample(100), AssembleStatus::kSampleReady);
  // 200 ms later the counter can be anything: no gap, no out-of-order judgement.
  const PushResult r = push_at(joints(3, 0), now_ + 200 * kMs);
  EXPECT_EQ(r.events, kEventResync);
  (void)push(joints(3, 1));
  EXPECT_EQ(push(joints(3, 2)).status, AssembleStatus::kSampleReady);
  EXPECT_EQ(c().resyncs, 2u);
  EXPECT_EQ(c().sequence_gaps + c().out_of_order, 0u);
  // An incomplete sample before a silence is still counted.
  (void)push(joints(4, 0));
  EXPECT_EQ(push_at(joints(200, 0), now_ + 200 * kMs).events, kEventResync | kEventIncomplete);
  EXPECT_EQ(c().incomplete_samples, 1u);
}

TEST_F(Assembler, ClockSteppingBackIsNoElapsedTime) {
  (void)push_at(joints(1, 0), now_);
  (void)push_at(joints(1, 1), now_ - 50 * kMs);
  EXPECT_EQ(push_at(joints(1, 2), now_).status, AssembleStatus::kSampleReady);
}

TEST_F(Assembler, LoadAndProcessLatchWithDefaultsFirst) {
  AssemblerConfig cfg;
  cfg.default_force_n = {0.0, -50.0, 0.0};
  cfg.default_damping_ratio = 0.031;
  assembler_.configure(cfg);
  EXPECT_TRUE(assembler_.load_is_default());
  EXPECT_TRUE(assembler_.process_is_default());
  EXPECT_EQ(assembler_.force_n()[1], -50.0);
  EXPECT_EQ(assembler_.damping_ratio(), 0.031);

  Frame f;
  (void)encode(LoadMessage{{10.0, 20.0, -30.0}, 0}, cfg.protocol, f);
  EXPECT_EQ(push(f).status, AssembleStatus::kLoadLatched);
  (void)encode(ProcessMessage{0.0485, 0}, cfg.protocol, f);
  EXPECT_EQ(push(f).status, AssembleStatus::kProcessLatched);
  EXPECT_FALSE(assembler_.load_is_default());
  EXPECT_NEAR(assembler_.force_n()[2], -30.0, 1e-9);
  EXPECT_NEAR(assembler_.damping_ratio(), 0.0485, 1e-12);

  // A bad LOAD / PROCESS never replaces the latched value.
  (void)encode(LoadMessage{{99.0, 99.0, 99.0}, 0}, cfg.protocol, f);
  f.data[7] ^= 0x55;
  const PushResult r = push(f);
  EXPECT_EQ(r.status, AssembleStatus::kRejected);
  EXPECT_EQ(r.decode, DecodeStatus::kBadCrc);
  EXPECT_NEAR(assembler_.force_n()[0], 10.0, 1e-9);
  (void)encode(ProcessMessage{0.5, 0}, cfg.protocol, f);
  f.data[3] = 1;
  seal(f, 0);
  EXPECT_EQ(push(f).decode, DecodeStatus::kReservedNonzero);
  EXPECT_NEAR(assembler_.damping_ratio(), 0.0485, 1e-12);
  EXPECT_EQ(c().load_latched, 1u);
  EXPECT_EQ(c().process_latched, 1u);

  assembler_.reset();
  EXPECT_TRUE(assembler_.load_is_default());
  EXPECT_EQ(assembler_.damping_ratio(), 0.031);
  EXPECT_EQ(c().load_latched, 1u);  // counters survive reset()
  assembler_.reset_counters();
  EXPECT_EQ(c().load_latched, 0u);
}

TEST_F(Assembler, EveryDecodeFailureCountedByCause) {
  ASSERT_EQ(push_sample(1), AssembleStatus::kSampleReady);
  Frame f = joints(2, 0);
  f.dlc = 6;
  EXPECT_EQ(push(f).decode, DecodeStatus::kWrongDlc);
  f = joints(2, 0);
  f.data[7] ^= 1;
  EXPECT_EQ(push(f).decode, DecodeStatus::kBadCrc);
  f = joints(2, 0);
  f.data[2] = 0x7F;  // q = 8.3 rad > 2 pi
  seal(f, 2);
  EXPECT_EQ(push(f).decode, DecodeStatus::kOutOfRange);
  (void)encode(ResultMessage{}, ProtocolConfig{}, f);  // output direction: not an input
  EXPECT_EQ(push(f).decode, DecodeStatus::kUnknownId);
  f.id = 0x555;
  EXPECT_EQ(push(f).decode, DecodeStatus::kUnknownId);
  (void)encode(ProcessMessage{}, ProtocolConfig{}, f);
  f.data[5] = 9;
  seal(f, 0);
  EXPECT_EQ(push(f).decode, DecodeStatus::kReservedNonzero);
  AssemblerCounters expected = zero();
  expected.frames_accepted = 3;
  expected.samples_complete = 1;
  expected.resyncs = 1;
  expected.wrong_dlc = 1;
  expected.bad_crc = 1;
  expected.out_of_range = 1;
  expected.unknown_id = 2;
  expected.reserved_nonzero = 1;
  const AssemblerCounters& got = c();
  EXPECT_EQ(got.frames_accepted, expected.frames_accepted);
  EXPECT_EQ(got.samples_complete, expected.samples_complete);
  EXPECT_EQ(got.resyncs, expected.resyncs);
  EXPECT_EQ(got.wrong_dlc, expected.wrong_dlc);
  EXPECT_EQ(got.bad_crc, expected.bad_crc);
  EXPECT_EQ(got.out_of_range, expected.out_of_range);
  EXPECT_EQ(got.unknown_id, expected.unknown_id);
  EXPECT_EQ(got.reserved_nonzero, expected.reserved_nonzero);
  // A rejected frame leaves the sample in progress alone: sample 2 still completes.
  ASSERT_EQ(push_sample(2), AssembleStatus::kSampleReady);
  EXPECT_EQ(c().sequence_gaps + c().incomplete_samples, 0u);
}

TEST_F(Assembler, ConfiguredBaseIdsAreHonoured) {
  AssemblerConfig cfg;
  cfg.protocol.input_base_id = 0x400;
  assembler_.configure(cfg);
  EXPECT_EQ(push(joints(1, 0)).decode, DecodeStatus::kUnknownId);  // 0x110 is foreign now
  for (int p = 0; p < 3; ++p) {
    JointsMessage m;
    m.pair = static_cast<JointPair>(p);
    m.sequence = 1;
    Frame f;
    (void)encode(m, cfg.protocol, f);
    EXPECT_EQ(f.id, 0x400 + p);
    (void)push(f);
  }
  EXPECT_EQ(c().samples_complete, 1u);
}

TEST_F(Assembler, TenThousandFramesNoHeap) {
  // Prepare outside the scope: a realistic stream with every kind of fault mixed in.
  std::vector<Frame> frames;
  frames.reserve(10'000);
  for (int seq = 0; frames.size() < 10'000; ++seq) {
    for (int p = 0; p < 3; ++p) frames.push_back(joints(seq & 0xFF, p));
    if (seq % 17 == 0) frames.push_back(joints(seq & 0xFF, 1));  // duplicate
    if (seq % 23 == 0) frames.back().data[7] ^= 0xFF;            // bad CRC
    if (seq % 29 == 0) frames.back().dlc = 5;                    // wrong DLC
  }
  frames.resize(10'000);
  std::uint32_t ready = 0;
  {
    stiffis::test::AllocationScope scope;
    for (const Frame& f : frames) {
      if (push(f).status == AssembleStatus::kSampleReady) ++ready;
    }
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_GT(ready, 3000u);
  EXPECT_EQ(ready, c().samples_complete);
}

TEST(AssemblerNames, EveryStatusHasAName) {
  for (int s = 0; s <= static_cast<int>(AssembleStatus::kRejected); ++s) {
    EXPECT_STRNE(to_string(static_cast<AssembleStatus>(s)), "?");
  }
}

}  // namespace
}  // namespace stiffis::canproto
