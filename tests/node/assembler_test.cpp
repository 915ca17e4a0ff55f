// SampleAssembler: the sequence rules of sample_assembler.h, case by case, with the counters
// checked exactly (the host simulator's fault-injection comparison relies on these numbers).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

#include <stiffis/canproto/crc8.h>
#include <stiffis/canproto/messages.h>
#include <stiffis/node/sample_assembler.h>
#include "allocation_counter.h"

namespace stiffis::node {
namespace {

using namespace canproto;  // the assembler speaks the codec's types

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

// Was HalfRangeDecidesAheadOrBehind (d = 128: behind, d = 127: a gap of 126). Since issue 15
// only counters within max_counter_delta (16) of the reference are the stream's: a lone frame
// farther away is foreign, and a complete sample farther away is a jump (resync), not a gap.
TEST_F(Assembler, WindowDecidesStreamLateOrForeign) {
  ASSERT_EQ(push_sample(100), AssembleStatus::kSampleReady);
  EXPECT_EQ(push(joints(100 - 16, 0)).status, AssembleStatus::kOutOfOrder);  // late, in window
  EXPECT_EQ(push(joints(100 - 17, 0)).status, AssembleStatus::kForeign);
  EXPECT_EQ(push(joints(100 + 17, 0)).status, AssembleStatus::kForeign);
  EXPECT_EQ(push(joints(100 + 128, 0)).status, AssembleStatus::kForeign);
  EXPECT_EQ(c().out_of_order, 1u);
  EXPECT_EQ(c().foreign_frames, 3u);
  ASSERT_EQ(push_sample(100 + 16), AssembleStatus::kSampleReady);  // the window's edge: a gap
  expect_sample(116);
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().samples_missed, 15u);
  // A complete sample 127 ahead: consistent, so answered, and the stream goes on from it.
  const std::uint32_t resyncs = c().resyncs;
  ASSERT_EQ(push_sample(116 + 127), AssembleStatus::kSampleReady);
  expect_sample(243);
  EXPECT_EQ(c().resyncs, resyncs + 1);
  EXPECT_EQ(c().foreign_frames, 4u);  // its first frame, before it proved consistent
  ASSERT_EQ(push_sample(244), AssembleStatus::kSampleReady);
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().incomplete_samples, 0u);
}

// The late frame of a sample dropped for its span used to be out of order. Since issue 15 a
// frame after a sample's span opens its counter afresh: the stream's first frame of a counter
// that a foreign frame used a moment before looks exactly like it, and must not be lost.
// The spread sample is still never produced.
TEST_F(Assembler, SampleSpreadOverMoreThanTheSpanIsDropped) {
  (void)push_at(joints(3, 0), now_);
  (void)push_at(joints(3, 1), now_ + 500'000);
  const PushResult r = push_at(joints(3, 2), now_ + 600'000);  // 1.1 ms after the first
  EXPECT_EQ(r.status, AssembleStatus::kPartStored);
  EXPECT_EQ(r.events, kEventIncomplete);
  EXPECT_EQ(c().incomplete_samples, 1u);
  EXPECT_EQ(c().samples_complete, 0u);
  ASSERT_EQ(push_sample(4), AssembleStatus::kSampleReady);  // next sample is normal
  EXPECT_EQ(c().incomplete_samples, 2u);                    // 3 opened afresh by its late frame
  EXPECT_EQ(c().sequence_gaps + c().out_of_order, 0u);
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

// Foreign node (issue 15): a valid JOINTS frame from another sender on our IDs. The stream
// here is samples 0..N-1, 20 ms apart (frames 10 us apart), as on the bus of the measurement.
class ForeignSender : public Assembler {
 protected:
  static constexpr std::int64_t kPeriodNs = 20 * kMs;
  std::int64_t start_of(int n) const { return 1'000 * kMs + n * kPeriodNs; }
  // Pushes part `part` of stream sample n at its slot in the period; returns the status.
  AssembleStatus stream(int n, int part) {
    return push_at(joints(n & 0xFF, part), start_of(n) + part * 10'000).status;
  }
  // Counts answered samples and checks each one carries the stream's values.
  void answer_if_ready(AssembleStatus st, int n) {
    if (st != AssembleStatus::kSampleReady) return;
    ++answered_;
    expect_sample(n);
  }
  // A counter far from n's (more than max_counter_delta = 16 either way).
  static bool far(int counter, int n) {
    const int d = (counter - n) & 0xFF;
    return d > 16 && d < 256 - 16;
  }
  int answered_ = 0;
};

TEST_F(ForeignSender, AfterASampleEveryCounterCostsNothing) {
  // Every possible counter, near or far, in the frame 5 ms after sample 4 of 0..9.
  for (int k = 0; k < 256; ++k) {
    assembler_.reset_counters();
    assembler_.reset();
    answered_ = 0;
    for (int n = 0; n < 10; ++n) {
      for (int p = 0; p < 3; ++p) answer_if_ready(stream(n, p), n);
      if (n == 4) (void)push_at(joints((4 + k) & 0xFF, k % 3), start_of(n) + 5 * kMs);
    }
    EXPECT_EQ(answered_, 10) << "foreign counter 4 + " << k;
    EXPECT_EQ(c().foreign_frames, far(4 + k, 4) ? 1u : 0u) << "foreign counter 4 + " << k;
    EXPECT_EQ(c().duplicates, k == 0 ? 1u : 0u);  // a copy of sample 4's counter
  }
}

TEST_F(ForeignSender, BeforeOrInsideASampleCostsAtMostThatSample) {
  // Every counter, placed 0.1 ms before sample 5's first frame, then between its first and
  // second, then between its second and third frame.
  for (int place = 0; place < 3; ++place) {
    for (int k = 0; k < 256; ++k) {
      assembler_.reset_counters();
      assembler_.reset();
      answered_ = 0;
      bool five = false;
      const int counter = (5 + k) & 0xFF;
      for (int n = 0; n < 10; ++n) {
        for (int p = 0; p < 3; ++p) {
          if (n == 5 && p == place) {
            const std::int64_t t = start_of(n) + p * 10'000 - (p == 0 ? 100'000 : 5'000);
            (void)push_at(joints(counter, (k + 1) % 3), t);
          }
          const AssembleStatus st = stream(n, p);
          if (n == 5 && st == AssembleStatus::kSampleReady) five = true;
          answer_if_ready(st, n);
        }
      }
      const bool is_far = far(counter, 4);  // from the reference: the last sample answered
      EXPECT_EQ(answered_, five ? 10 : 9) << "place " << place << " counter 5 + " << k;
      // A frame far from the stream is not even taken for the sample it overlaps.
      if (is_far) {
        EXPECT_TRUE(five) << "place " << place << " counter 5 + " << k;
      }
      EXPECT_EQ(c().foreign_frames, is_far ? 1u : 0u);
    }
  }
}

TEST_F(ForeignSender, RandomCountersAfterEverySampleCostNothingAndAreCountedExactly) {
  // 300 samples (the counter wraps), a foreign frame at a pseudo-random counter and part
  // 2..18 ms after each: the measured scenario, many times over.
  std::uint32_t lcg = 12345;
  std::uint32_t far_count = 0;
  for (int n = 0; n < 300; ++n) {
    for (int p = 0; p < 3; ++p) answer_if_ready(stream(n, p), n);
    lcg = lcg * 1'103'515'245u + 12'345u;
    const int counter = static_cast<int>(lcg >> 24);
    const std::int64_t offset_ns = (2 + static_cast<std::int64_t>((lcg >> 8) % 17)) * kMs;
    if (far(counter, n & 0xFF)) ++far_count;
    (void)push_at(joints(counter, static_cast<int>((lcg >> 16) % 3)), start_of(n) + offset_ns);
  }
  EXPECT_EQ(answered_, 300);
  EXPECT_EQ(c().foreign_frames, far_count);
  EXPECT_GT(far_count, 200u);  // most random counters are far: the test is not vacuous
}

TEST_F(ForeignSender, ReferenceMovesOnlyOnACompleteConsistentSample) {
  for (int p = 0; p < 3; ++p) (void)stream(0, p);
  // A partial foreign sample (two frames of counter 100): never answered, the stream goes on.
  EXPECT_EQ(push_at(joints(100, 0), start_of(0) + 5 * kMs).status, AssembleStatus::kForeign);
  EXPECT_EQ(push_at(joints(100, 1), start_of(0) + 5 * kMs + 10'000).status,
            AssembleStatus::kPartStored);
  // A copy of sample 0, after the foreign frames: still not answered twice.
  EXPECT_EQ(push_at(joints(0, 2), start_of(0) + 7 * kMs).status, AssembleStatus::kDuplicate);
  for (int n = 1; n < 4; ++n)
    for (int p = 0; p < 3; ++p) answer_if_ready(stream(n, p), n);
  EXPECT_EQ(answered_, 3);
  EXPECT_EQ(c().foreign_frames, 1u);
  EXPECT_EQ(c().resyncs, 1u);
  EXPECT_EQ(c().incomplete_samples + c().sequence_gaps + c().out_of_order, 0u);
  // A complete foreign sample is consistent: answered (with its own values), and the stream's
  // next sample, now far from the reference, is adopted back the same way.
  std::int64_t t = start_of(3) + 5 * kMs;
  for (int p = 0; p < 3; ++p) (void)push_at(joints(150, p), t += 10'000);
  expect_sample(150);
  EXPECT_EQ(c().resyncs, 2u);
  for (int n = 4; n < 6; ++n)
    for (int p = 0; p < 3; ++p) answer_if_ready(stream(n, p), n);
  EXPECT_EQ(answered_, 5);
  EXPECT_EQ(c().resyncs, 3u);
  EXPECT_EQ(c().foreign_frames, 3u);  // 150's first frame, then 4's
}

TEST_F(ForeignSender, NearCounterInsideASampleIsCountedAsTheStreamFaultItImitates) {
  // The header's example: 10/0 F=12 10/1 10/2 | 11 | 12.
  for (int p = 0; p < 3; ++p) (void)stream(9, p);
  (void)stream(10, 0);
  (void)push_at(joints(12, 1), start_of(10) + 5'000);
  EXPECT_EQ(stream(10, 1), AssembleStatus::kOutOfOrder);
  EXPECT_EQ(stream(10, 2), AssembleStatus::kOutOfOrder);
  for (int n = 11; n < 13; ++n)
    for (int p = 0; p < 3; ++p) answer_if_ready(stream(n, p), n);
  EXPECT_EQ(answered_, 2);
  EXPECT_EQ(c().incomplete_samples, 2u);
  EXPECT_EQ(c().out_of_order, 2u);
  EXPECT_EQ(c().sequence_gaps, 1u);
  EXPECT_EQ(c().samples_missed, 1u);
  EXPECT_EQ(c().foreign_frames, 0u);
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
  frames.resize(10'000);  // readme-tests: zero-heap 10,000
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
  for (int s = 0; s <= static_cast<int>(AssembleStatus::kForeign); ++s) {
    EXPECT_STRNE(to_string(static_cast<AssembleStatus>(s)), "?");
  }
}

}  // namespace
}  // namespace stiffis::node
