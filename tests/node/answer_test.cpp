// The node's answer on the wire: a cycle::Result mapped to RESULT / INDICES / STATUS
// (quantization and saturation as the protocol says), every cycle state and class mapped to the
// wire's, the answered sample's sequence in every frame, and the whole per-frame path
// (decode -> assemble -> pipeline -> encode) without a heap allocation.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <vector>

#include <stiffis/canproto/crc8.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/sample_assembler.h>
#include "allocation_counter.h"
#include "node_fixture.h"

namespace stiffis::node {
namespace {

TEST(Answer, QuantizesAndSaturatesIntoTheFrames) {
  cycle::Result r;
  r.working_stiffness_n_per_mm = 1234.56;  // -> 12346 x 0.1
  r.deformation_um = 40.5;                 // -> 405 x 0.1
  r.stability = 16.3234;                   // -> 16323 x 0.001
  r.normal_stiffness_n_per_mm = 1e9;       // saturates at 6553.5
  r.min_stiffness_n_per_mm = -3.0;         // saturates at 0
  r.condition_number = 3.14159;            // -> 314 x 0.01
  ResultFrames frames;
  const canproto::ProtocolConfig protocol;
  const std::uint8_t flags = encode_answer(r, 42, protocol, frames);
  EXPECT_EQ(flags & canproto::kEncodeClamped, canproto::kEncodeClamped);

  canproto::ResultMessage result;
  ASSERT_EQ(canproto::decode(frames.result, protocol, result), canproto::DecodeStatus::kOk);
  EXPECT_EQ(frames.result.id, 0x190);
  EXPECT_EQ(result.sequence, 42);
  EXPECT_NEAR(result.working_stiffness_n_per_mm, 1234.6, 1e-9);
  EXPECT_NEAR(result.deformation_um, 40.5, 1e-9);
  EXPECT_NEAR(result.stability, 16.323, 1e-9);
  canproto::IndicesMessage indices;
  ASSERT_EQ(canproto::decode(frames.indices, protocol, indices), canproto::DecodeStatus::kOk);
  EXPECT_EQ(frames.indices.id, 0x192);
  EXPECT_EQ(indices.sequence, 42);
  EXPECT_NEAR(indices.normal_stiffness_n_per_mm, 6553.5, 1e-9);
  EXPECT_EQ(indices.min_translational_stiffness_n_per_mm, 0.0);
  EXPECT_NEAR(indices.condition_number, 3.14, 1e-9);
  // Raw little-endian check of one field, independent of the decoder: 12346 = 0x303A.
  EXPECT_EQ(frames.result.data[0], 0x3A);
  EXPECT_EQ(frames.result.data[1], 0x30);
  EXPECT_EQ(frames.result.data[7], canproto::frame_crc(frames.result));

  r.normal_stiffness_n_per_mm = 100.0;
  r.min_stiffness_n_per_mm = 50.0;
  EXPECT_EQ(encode_answer(r, 42, protocol, frames), 0);  // all in range: no flag
}

TEST(Answer, StatusForCarriesStateClassFlagsAndSequence) {
  cycle::Result r;
  r.state = cycle::State::kSingular;
  r.stability_class = cycle::StabilityClass::kHigh;
  r.inputs_clamped = true;
  const canproto::StatusMessage status = status_for(r, 9);
  EXPECT_EQ(status.state, canproto::State::kSingular);
  EXPECT_EQ(status.stability_class, canproto::StabilityClass::kHigh);
  EXPECT_EQ(status.flags, canproto::kFlagInputClamped);
  EXPECT_EQ(status.sequence, 9);
}

TEST(Answer, EveryCycleStateAndClassHasItsWireValue) {
  EXPECT_EQ(to_wire(cycle::State::kOk), canproto::State::kOk);
  EXPECT_EQ(to_wire(cycle::State::kSingular), canproto::State::kSingular);
  EXPECT_EQ(to_wire(cycle::State::kNoRuleFired), canproto::State::kNoRuleFired);
  EXPECT_EQ(to_wire(cycle::State::kFault), canproto::State::kFault);
  EXPECT_EQ(to_wire(cycle::StabilityClass::kLess), canproto::StabilityClass::kLess);
  EXPECT_EQ(to_wire(cycle::StabilityClass::kModerate), canproto::StabilityClass::kModerate);
  EXPECT_EQ(to_wire(cycle::StabilityClass::kHigh), canproto::StabilityClass::kHigh);
  cycle::Result r;
  EXPECT_EQ(status_flags(r), 0);
  r.inputs_clamped = true;
  EXPECT_EQ(status_flags(r), canproto::kFlagInputClamped);
}

class AnswerPath : public ::testing::Test, public fake::NodeFixture {
 protected:
  std::unique_ptr<cycle::Workspace> ws = std::make_unique<cycle::Workspace>();
  cycle::Result result;
};

// The answer names its sample: every counter value, over random postures, comes back in both
// frames (the cycle itself knows no sequence; the node carries it from the sample).
TEST_F(AnswerPath, EveryFrameCarriesTheSequenceOfItsSample) {
  const canproto::ProtocolConfig protocol;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 2000; ++i) {
    JointSample sample;
    for (double& q : sample.q_rad) q = angle(random);
    sample.sequence = static_cast<std::uint8_t>(i);
    ResultFrames frames;
    std::uint8_t flags = 0;
    ASSERT_EQ(answer_sample(*model, *rules, *ws, sample, {0.0, -50.0, 0.0}, 0.05, protocol, result,
                            frames, flags),
              cycle::CycleStatus::kPublished)
        << i;
    canproto::ResultMessage m;
    ASSERT_EQ(canproto::decode(frames.result, protocol, m), canproto::DecodeStatus::kOk);
    EXPECT_EQ(m.sequence, static_cast<std::uint8_t>(i));
    canproto::IndicesMessage indices;
    ASSERT_EQ(canproto::decode(frames.indices, protocol, indices), canproto::DecodeStatus::kOk);
    EXPECT_EQ(indices.sequence, static_cast<std::uint8_t>(i));
    EXPECT_EQ(status_for(result, sample.sequence).sequence, static_cast<std::uint8_t>(i));
  }
}

// An unpublishable sample encodes nothing and says so.
TEST_F(AnswerPath, ARejectedSampleEncodesNothing) {
  JointSample sample;
  sample.q_rad[0] = std::nan("");
  ResultFrames frames;
  std::uint8_t flags = 0xFF;
  EXPECT_EQ(answer_sample(*model, *rules, *ws, sample, {0.0, -50.0, 0.0}, 0.05,
                          canproto::ProtocolConfig{}, result, frames, flags),
            cycle::CycleStatus::kJointsRejected);
  EXPECT_EQ(flags, 0);
  EXPECT_EQ(frames.result, canproto::Frame{});
  EXPECT_EQ(to_wire(result.state), canproto::State::kFault);
}

// The per-frame path of the firmware minus the socket: frames in, answers out, 10,000 samples
// (with LOAD and PROCESS frames mixed in) without a single heap allocation.
TEST_F(AnswerPath, PerFramePathAllocatesNothing) {
  const canproto::ProtocolConfig protocol;
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<canproto::Frame> frames;
  constexpr int kSamples = 10'000;
  frames.reserve(kSamples * 3 + kSamples / 50 * 2);
  for (int i = 0; i < kSamples; ++i) {
    const auto sequence = static_cast<std::uint8_t>(i);
    for (std::uint8_t pair = 0; pair < 3; ++pair) {
      canproto::JointsMessage m;
      m.pair = static_cast<canproto::JointPair>(pair);
      m.q_rad = {angle(random), angle(random)};
      m.sequence = sequence;
      canproto::Frame f;
      (void)canproto::encode(m, protocol, f);
      frames.push_back(f);
    }
    if (i % 50 == 0) {
      canproto::LoadMessage load;
      load.force_n = {0.0, -50.0 - i % 7, 1.0};
      canproto::Frame f;
      (void)canproto::encode(load, protocol, f);
      frames.push_back(f);
      canproto::ProcessMessage process_message;
      process_message.damping_ratio = 0.03 + 0.0001 * (i % 300);
      (void)canproto::encode(process_message, protocol, f);
      frames.push_back(f);
    }
  }
  auto assembler = std::make_unique<SampleAssembler>();
  JointSample sample;
  ResultFrames out;
  std::uint8_t encode_flags = 0;
  std::uint64_t answered = 0;
  std::uint64_t checksum = 0;

  test::AllocationScope scope;
  std::int64_t now_ns = 0;
  for (const canproto::Frame& frame : frames) {
    now_ns += 100'000;
    const PushResult pushed = assembler->push(frame, now_ns, sample);
    if (pushed.status != AssembleStatus::kSampleReady) continue;
    if (answer_sample(*model, rules->rules, *ws, sample, assembler->force_n(),
                      assembler->damping_ratio(), protocol, result, out,
                      encode_flags) == cycle::CycleStatus::kPublished) {
      checksum += std::uint64_t{out.result.data[7]} + out.indices.data[7];
      ++answered;
    }
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_EQ(answered, static_cast<std::uint64_t>(kSamples));
  // Every LOAD frame differs from the previous force (-50 - i % 7 N with i stepping by 50).
  EXPECT_EQ(ws->counters.load_changes, 200u);
  EXPECT_GT(checksum, 0u);
}

}  // namespace
}  // namespace stiffis::node
