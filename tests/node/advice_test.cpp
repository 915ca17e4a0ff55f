// The node's ADVICE path: the frame is planner::search_tool_axis's answer for the sample,
// quantized as the protocol says; the schedule is the 1st, k+1st, ... published sample; a
// sample the cycle does not publish, or a search that fails, sends nothing, is not counted as a
// search that succeeded and leaves the last good advice alone; the receive cycle sends ADVICE
// right after RESULT and INDICES and counts the search in its compute time (its zero-heap proof is
// node_test's and the firmware loop test's, with ADVICE on).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <stiffis/canproto/messages.h>
#include <stiffis/node/advice.h>
#include <stiffis/node/receive_cycle.h>
#include "fakes.h"
#include "node_fixture.h"

namespace stiffis::node {
namespace {

using fake::FakeClock;
using fake::FixedRules;
using fake::joints_frames;
using fake::kPosture;
using fake::RecordingSink;

const std::array<double, 3> kDefaultForce = {0.0, -50.0, 0.0};

JointSample sample_at(const std::array<double, 6>& q, std::uint8_t seq) {
  JointSample s;
  s.q_rad = q;
  s.sequence = seq;
  return s;
}

AdviceSetup enabled(std::uint32_t every_n_cycles = 1) {
  AdviceSetup a;
  a.enabled = true;
  a.every_n_cycles = every_n_cycles;
  return a;
}

// The UR5e with a tool whose TCP is off the flange axis (100 mm along y, 150 mm along z): with
// the flange itself as end frame every rotation about the tool axis is the same arm posture, so
// the search would always (rightly) advise rotation 0.
std::unique_ptr<cycle::Model> model_with_tool() {
  cycle::Settings settings;
  settings.robot = *kinematics::find_ur_preset("ur5e");
  settings.robot.has_tool = true;
  settings.robot.tool.translation_m = kinematics::Vector3(0.0, 0.1, 0.15);
  auto model = std::make_unique<cycle::Model>();
  EXPECT_EQ(cycle::prepare(settings, *model), cycle::SetupError::kNone);
  return model;
}

class Advice : public ::testing::Test, public fake::NodeFixture {
 protected:
  // answer_sample() for `sample`, as the receive cycle calls it before advise_sample().
  void answer(const JointSample& sample) {
    cycle::Result result;
    ResultFrames frames;
    std::uint8_t flags = 0;
    ASSERT_EQ(answer_sample(*tool_model, *rules, *cycle_ws, sample, kDefaultForce, 0.05, protocol,
                            result, frames, flags),
              cycle::CycleStatus::kPublished);
  }
  std::unique_ptr<cycle::Model> tool_model = model_with_tool();
  const canproto::ProtocolConfig protocol{};
  std::unique_ptr<cycle::Workspace> cycle_ws = std::make_unique<cycle::Workspace>();
  AdviceWorkspace ws;
};

TEST_F(Advice, TheFrameIsTheSearchsAnswerQuantized) {
  const JointSample sample = sample_at(kPosture, 9);
  answer(sample);
  canproto::Frame frame;
  ASSERT_EQ(advise_sample(enabled(), *cycle_ws, sample, protocol, ws, frame), AdviceStatus::kReady);

  // The same search, called here directly on a kernel model prepared for the same load.
  stiffness::Workspace kernel_ws;
  planner::ToolAxisAdvice want;
  kinematics::JointVector q;
  for (Eigen::Index j = 0; j < 6; ++j) q[j] = kPosture[static_cast<std::size_t>(j)];
  ASSERT_EQ(planner::search_tool_axis(tool_model->kernel, kernel_ws, q, AdviceSetup{}.search, want),
            planner::SearchStatus::kOk);
  // A real hint, not the trivial "stay": the frame carries a rotation and a gain.
  EXPECT_NE(want.rotation_rad, 0.0);
  EXPECT_GT(want.objective_best - want.objective_now, 1.0);
  canproto::AdviceMessage got;
  ASSERT_EQ(canproto::decode(frame, protocol, got), canproto::DecodeStatus::kOk);
  EXPECT_EQ(frame.id, 0x193);
  EXPECT_EQ(got.sequence, 9);
  // Within half an LSB of the unquantized values (0.005 deg, 0.05 N/mm).
  EXPECT_NEAR(got.rotation_deg, want.rotation_rad * 180.0 / std::numbers::pi, 0.005 + 1e-9);
  EXPECT_NEAR(got.objective_n_per_mm, want.objective_best, 0.05 + 1e-9);
  EXPECT_NEAR(got.gain_n_per_mm, want.objective_best - want.objective_now, 0.05 + 1e-9);
  // The default objective is the cycle's own working stiffness at the current posture.
  EXPECT_NEAR(want.objective_now, cycle_ws->kernel_output.working_stiffness_n_per_mm, 1e-9);
  EXPECT_TRUE(ws.have_last);
  EXPECT_EQ(ws.last_sequence, 9);
  EXPECT_EQ(ws.last.objective_best, want.objective_best);
  EXPECT_EQ(ws.counters.ready, 1u);
}

TEST_F(Advice, OffAndNotDueSamplesSendNothing) {
  const JointSample sample = sample_at(kPosture, 1);
  answer(sample);
  canproto::Frame frame;
  const canproto::Frame untouched = frame;
  EXPECT_EQ(advise_sample(AdviceSetup{}, *cycle_ws, sample, protocol, ws, frame),
            AdviceStatus::kOff);
  EXPECT_EQ(ws.counters.published_samples, 0u);  // off: not even counted
  // every 3rd: the 1st, 4th and 7th of 8 published samples are searched.
  std::vector<int> searched;
  for (int n = 1; n <= 8; ++n) {
    const AdviceStatus s = advise_sample(enabled(3), *cycle_ws, sample, protocol, ws, frame);
    if (s == AdviceStatus::kReady) {
      searched.push_back(n);
      frame = untouched;
    } else {
      EXPECT_EQ(s, AdviceStatus::kNotDue);
      EXPECT_EQ(frame, untouched) << n;
    }
  }
  EXPECT_EQ(searched, (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(ws.counters.published_samples, 8u);
  EXPECT_EQ(ws.counters.searches, 3u);
}

TEST_F(Advice, AFailedSearchSendsNothingAndKeepsTheLastGoodAdvice) {
  const JointSample good = sample_at(kPosture, 4);
  answer(good);
  canproto::Frame frame;
  ASSERT_EQ(advise_sample(enabled(), *cycle_ws, good, protocol, ws, frame), AdviceStatus::kReady);
  const planner::ToolAxisAdvice kept = ws.last;
  const canproto::Frame sent = frame;

  std::array<double, 6> nan_q = kPosture;
  nan_q[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(advise_sample(enabled(), *cycle_ws, sample_at(nan_q, 5), protocol, ws, frame),
            AdviceStatus::kSearchFailed);
  EXPECT_EQ(ws.last_search, planner::SearchStatus::kRejectedInput);
  AdviceSetup bad = enabled();
  bad.search.samples = 0;
  EXPECT_EQ(advise_sample(bad, *cycle_ws, good, protocol, ws, frame), AdviceStatus::kSearchFailed);
  EXPECT_EQ(ws.last_search, planner::SearchStatus::kSettingsInvalid);

  EXPECT_EQ(frame, sent);  // written only when ready
  EXPECT_EQ(ws.last_sequence, 4);
  EXPECT_EQ(ws.last.objective_best, kept.objective_best);
  EXPECT_EQ(ws.last.rotation_rad, kept.rotation_rad);
  EXPECT_EQ(ws.counters.search_failed, 2u);
  EXPECT_EQ(ws.counters.ready, 1u);
}

TEST(AdviceEncoding, NaNIsFlaggedNotSentAndRangesSaturate) {
  const canproto::ProtocolConfig protocol;
  canproto::Frame frame;
  planner::ToolAxisAdvice a;
  a.rotation_rad = std::numbers::pi / 2;  // 90 deg = 9000
  a.objective_now = 1000.0;
  a.objective_best = 1234.5;
  EXPECT_EQ(encode_advice(a, 3, protocol, frame), 0);
  EXPECT_EQ(frame.data[0], 0x28);  // 9000 = 0x2328
  EXPECT_EQ(frame.data[1], 0x23);
  canproto::AdviceMessage m;
  ASSERT_EQ(canproto::decode(frame, protocol, m), canproto::DecodeStatus::kOk);
  EXPECT_DOUBLE_EQ(m.gain_n_per_mm, 234.5);
  a.objective_now = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(encode_advice(a, 3, protocol, frame) & canproto::kEncodeNotFinite, 0);
  a.objective_now = 0.0;
  a.objective_best = 1e9;
  EXPECT_EQ(encode_advice(a, 3, protocol, frame), canproto::kEncodeClamped);
}

class AdviceCycle : public ::testing::Test, public fake::NodeFixture {
 protected:
  ReceiveSetup setup(std::uint32_t every_n_cycles) const {
    ReceiveSetup s;
    s.model = tool_model.get();
    s.deadline_ns = 500'000;
    s.advice = enabled(every_n_cycles);
    // Wide decode limits, so that a posture the kernel refuses (|q| > 2 pi) reaches the cycle.
    s.assembler.protocol.max_abs_joint_urad = canproto::kInt24Max;
    return s;
  }
  std::unique_ptr<cycle::Model> tool_model = model_with_tool();
  FakeClock clock;
  RecordingSink sink{4096};
  SharedState shared;
  FixedRules source{*rules};
};

TEST_F(AdviceCycle, AdviceFollowsResultAndIndicesOnScheduledSamplesOnly) {
  const ReceiveSetup s = setup(2);
  auto cycle = std::make_unique<ReceiveCycle>(s, source, shared, clock);
  auto ws = std::make_unique<cycle::Workspace>();
  AdviceWorkspace expected_ws;
  std::vector<std::size_t> frames_per_sample;
  for (std::uint8_t seq = 0; seq < 5; ++seq) {
    std::array<double, 6> q = kPosture;
    q[0] += 0.01 * seq;
    if (seq == 2) q[1] = 7.0;  // refused by the kernel: not published, not in the schedule
    cycle->begin_wakeup();
    const std::size_t before = sink.frames().size();
    JointSample sample;
    auto assembler = std::make_unique<SampleAssembler>();
    assembler->configure(s.assembler);
    for (const canproto::Frame& f : joints_frames(q, seq, s.assembler.protocol)) {
      cycle->on_frame(f, 0, sink);
      (void)assembler->push(f, 0, sample);
    }
    frames_per_sample.push_back(sink.frames().size() - before);
    cycle::Result result;
    ResultFrames frames;
    std::uint8_t flags = 0;
    if (answer_sample(*tool_model, *rules, *ws, sample, kDefaultForce, 0.05, s.assembler.protocol,
                      result, frames, flags) != cycle::CycleStatus::kPublished) {
      continue;
    }
    canproto::Frame want;
    if (advise_sample(s.advice, *ws, sample, s.assembler.protocol, expected_ws, want) ==
        AdviceStatus::kReady) {
      ASSERT_EQ(sink.frames().size(), before + 3);
      EXPECT_EQ(sink.frames()[before], frames.result);
      EXPECT_EQ(sink.frames()[before + 1], frames.indices);
      EXPECT_EQ(sink.frames()[before + 2], want);  // byte for byte
    }
  }
  // Published samples 1, 2, (refused), 3, 4: the 1st and the 3rd are searched.
  EXPECT_EQ(frames_per_sample, (std::vector<std::size_t>{3, 2, 0, 3, 2}));
  EXPECT_EQ(cycle->counters().advice_sent, 2u);
  EXPECT_EQ(cycle->advice().counters.published_samples, 4u);
  EXPECT_EQ(cycle->advice().last_sequence, 3);
}

TEST_F(AdviceCycle, TheSearchIsInTheComputeTimeAndARefusedAdviceIsCounted) {
  auto cycle = std::make_unique<ReceiveCycle>(setup(1), source, shared, clock);
  cycle->begin_wakeup();
  clock.step_ns = 300'000;  // each of the three reads 300 us apart: 600 us > the 500 us deadline
  RecordingSink two{2};     // RESULT and INDICES go, ADVICE is refused
  for (const canproto::Frame& f : joints_frames(kPosture, 1)) cycle->on_frame(f, 0, two);
  EXPECT_EQ(clock.reads, 3);
  EXPECT_EQ(cycle->compute_time().max(), 600'000u);
  EXPECT_EQ(cycle->answer_latency().count(), 1u);
  EXPECT_EQ(cycle->counters().deadline_overruns, 1u);
  EXPECT_EQ(cycle->counters().advice_sent, 0u);
  EXPECT_EQ(cycle->counters().advice_dropped, 1u);
  EXPECT_EQ(cycle->counters().send_dropped, 0u);  // RESULT/INDICES only
}

}  // namespace
}  // namespace stiffis::node
