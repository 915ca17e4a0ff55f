// The firmware's loop body without a bus: the node's ReceiveCycle (decode -> assemble -> pipeline
// -> encode -> send) on the firmware's clock and rule exchange, against the node's answer called
// directly, with zero heap over 10,000 samples; the lock-free rule hand-over under a concurrent
// reloader; start-up set-up errors. (The supervision tick is tests/node/supervisor_test.cpp.)
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include <stiffis/canproto/crc8.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/receive_cycle.h>
#include "../node/fakes.h"
#include "allocation_counter.h"
#include "loop/config.h"
#include "loop/firmware_stats.h"
#include "loop/linux_clock.h"
#include "loop/log_ring.h"
#include "loop/rule_exchange.h"
#include "loop/rule_loader.h"
#include "loop/setup.h"
#include "loop/stats_handoff.h"
#include "loop/summary.h"

namespace stiffis::firmware {
namespace {

const std::string kSource = STIFFIS_SOURCE_DIR;
const std::string kShippedConfig = kSource + "/firmware/stiffis.conf";

using node::CycleSnapshot;
using node::ReceiveCycle;
using node::ReceiveSetup;
using node::SharedState;
// A sink with fixed capacity, so that sending allocates nothing.
using BufferSink = node::fake::RecordingSink;

// The shipped config, robot and rules, set up as the firmware does at start-up.
struct ShippedSetup {
  FirmwareConfig config;
  CycleSetup setup;
  std::unique_ptr<cycle::Model> model = std::make_unique<cycle::Model>();
  std::unique_ptr<cycle::RuleSet> rules = std::make_unique<cycle::RuleSet>();

  ShippedSetup() {
    const ConfigResult loaded = load_config(kShippedConfig);
    EXPECT_TRUE(loaded.config.has_value()) << loaded.error;
    config = loaded.config.value_or(FirmwareConfig{});
    std::string error;
    EXPECT_TRUE(build_cycle_setup(config, setup, error)) << error;
    EXPECT_EQ(cycle::prepare(setup.settings, *model), cycle::SetupError::kNone);
    EXPECT_TRUE(load_rule_set(config.rule_file, rule_bindings(config, setup), *rules, error))
        << error;
  }
};

std::vector<canproto::Frame> joint_frames(const std::array<double, 6>& q, std::uint8_t sequence,
                                          const canproto::ProtocolConfig& protocol) {
  std::vector<canproto::Frame> frames;
  for (std::size_t pair = 0; pair < 3; ++pair) {
    canproto::JointsMessage m;
    m.pair = static_cast<canproto::JointPair>(pair);
    m.q_rad = {q[2 * pair], q[2 * pair + 1]};
    m.sequence = sequence;
    canproto::Frame f;
    (void)canproto::encode(m, protocol, f);
    frames.push_back(f);
  }
  return frames;
}

constexpr double kDeg = M_PI / 180.0;
const std::array<double, 6> kPosture = {-3.47 * kDeg, 38.67 * kDeg, 12.19 * kDeg,
                                        48.79 * kDeg, 25.62 * kDeg, -5.29 * kDeg};

class Loop : public ::testing::Test {
 protected:
  ShippedSetup shipped;
  SharedState shared;
  MonotonicClock clock;  // the firmware's node clock
  std::unique_ptr<RuleExchange> exchange = std::make_unique<RuleExchange>(*shipped.rules);
  std::unique_ptr<ReceiveCycle> cycle;

  void SetUp() override {
    ReceiveSetup setup;
    setup.model = shipped.model.get();
    setup.assembler = shipped.setup.assembler;
    setup.deadline_ns = 1'000'000'000;  // no overrun from a slow (sanitizer) build
    cycle = std::make_unique<ReceiveCycle>(setup, *exchange, shared, clock);
  }
  const canproto::ProtocolConfig& protocol() const { return shipped.setup.assembler.protocol; }
};

TEST_F(Loop, ShippedConfigSetsUpTheStudyLoadAndBindings) {
  EXPECT_EQ(shipped.setup.assembler.default_force_n, (std::array<double, 3>{0.0, -50.0, 0.0}));
  EXPECT_EQ(shipped.setup.assembler.default_damping_ratio, 0.05);
  EXPECT_EQ(shipped.setup.settings.kernel.working_wrench[1], -50.0);
  EXPECT_EQ(shipped.setup.robot_description, "preset ur5e");
  EXPECT_EQ(shipped.rules->system.input_count, 3);
  EXPECT_EQ(shipped.rules->input_quantity[0], cycle::Quantity::kWorkingStiffness);
  EXPECT_EQ(shipped.rules->input_quantity[1], cycle::Quantity::kDeformation);
  EXPECT_EQ(shipped.rules->input_quantity[2], cycle::Quantity::kDamping);
}

TEST_F(Loop, AnswersOneSampleWithResultAndIndicesEqualToThePipeline) {
  BufferSink sink(8);
  cycle->begin_wakeup();
  std::int64_t t = 1'000'000;
  for (const canproto::Frame& f : joint_frames(kPosture, 5, protocol())) {
    cycle->on_frame(f, t += 1000, sink);
  }
  ASSERT_EQ(sink.frames().size(), 2u);  // RESULT and INDICES, in the same wake-up

  // Expected: the pipeline on the decoded (1 urad quantized) sample, encoded the same way.
  node::JointSample sample;
  for (std::size_t j = 0; j < 6; ++j) sample.q_rad[j] = std::round(kPosture[j] * 1e6) * 1e-6;
  sample.sequence = 5;
  auto ws = std::make_unique<cycle::Workspace>();
  cycle::Result expected;
  node::ResultFrames frames;
  std::uint8_t encode_flags = 0;
  ASSERT_EQ(node::answer_sample(*shipped.model, *shipped.rules, *ws, sample, {0.0, -50.0, 0.0},
                                0.05, protocol(), expected, frames, encode_flags),
            cycle::CycleStatus::kPublished);
  EXPECT_EQ(sink.frames()[0], frames.result);
  EXPECT_EQ(sink.frames()[1], frames.indices);
  EXPECT_EQ(sink.frames()[0].data[6], 5);  // the answered sample's sequence

  const CycleSnapshot snapshot = CycleSnapshot::unpack(shared.snapshot.load());
  EXPECT_TRUE(snapshot.valid);
  EXPECT_EQ(snapshot.sequence, 5);
  EXPECT_EQ(snapshot.state, node::to_wire(expected.state));
  EXPECT_EQ(snapshot.stability_class, node::to_wire(expected.stability_class));
  EXPECT_EQ(cycle->counters().samples, 1u);
  EXPECT_EQ(cycle->counters().results_sent, 1u);
  EXPECT_EQ(cycle->counters().indices_sent, 1u);
  EXPECT_EQ(cycle->compute_time().count(), 1u);
}

TEST_F(Loop, PartialSampleNeverAnswersAndBadFramesAreCountedAndFlagged) {
  BufferSink sink(16);
  cycle->begin_wakeup();
  auto frames = joint_frames(kPosture, 1, protocol());
  cycle->on_frame(frames[0], 1000, sink);
  cycle->on_frame(frames[1], 2000, sink);  // JOINTS_56 of sample 1 never comes
  auto next = joint_frames(kPosture, 2, protocol());
  canproto::Frame corrupt = next[0];
  corrupt.data[7] ^= 0x55;  // CRC error
  cycle->on_frame(corrupt, 3000, sink);
  canproto::Frame short_frame = next[1];
  short_frame.dlc = 7;
  cycle->on_frame(short_frame, 4000, sink);
  cycle->on_frame(next[1], 5000, sink);  // starts sample 2: sample 1 dropped as incomplete
  EXPECT_TRUE(sink.frames().empty());
  EXPECT_EQ(cycle->assembler_counters().bad_crc, 1u);
  EXPECT_EQ(cycle->assembler_counters().wrong_dlc, 1u);
  EXPECT_EQ(cycle->assembler_counters().incomplete_samples, 1u);
  const std::uint8_t flags = shared.pending_flags.exchange(0);
  EXPECT_NE(flags & canproto::kFlagCrcError, 0);
  EXPECT_NE(flags & canproto::kFlagSequenceGap, 0);
  EXPECT_EQ(cycle->counters().samples, 0u);
}

TEST_F(Loop, ForeignJointsFrameIsCountedAndFlaggedAndCostsNoAnswer) {
  BufferSink sink(16);
  cycle->begin_wakeup();
  std::int64_t t_ns = 1000;
  for (const auto& f : joint_frames(kPosture, 1, protocol())) cycle->on_frame(f, t_ns += 10, sink);
  (void)shared.pending_flags.exchange(0);
  // 5 ms later a valid frame of another node, its counter far from the stream's (issue 15).
  cycle->on_frame(joint_frames(kPosture, 200, protocol())[0], t_ns += 5'000'000, sink);
  EXPECT_NE(shared.pending_flags.exchange(0) & canproto::kFlagForeignSender, 0);
  t_ns += 15'000'000;
  for (const auto& f : joint_frames(kPosture, 2, protocol())) cycle->on_frame(f, t_ns += 10, sink);
  EXPECT_EQ(cycle->counters().samples, 2u);
  EXPECT_EQ(cycle->assembler_counters().foreign_frames, 1u);
  EXPECT_EQ(shared.pending_flags.load() & canproto::kFlagForeignSender, 0);
}

TEST_F(Loop, RefusedSendsAreCountedNotRetried) {
  BufferSink sink(8);
  sink.refuse(true);
  cycle->begin_wakeup();
  for (const canproto::Frame& f : joint_frames(kPosture, 1, protocol()))
    cycle->on_frame(f, 1, sink);
  EXPECT_EQ(cycle->counters().samples, 1u);
  EXPECT_EQ(cycle->counters().results_sent, 0u);
  EXPECT_EQ(cycle->counters().send_dropped, 2u);
}

TEST_F(Loop, APartlyQueuedAnswerCountsEachFrame) {
  BufferSink sink(1);  // room for RESULT only: INDICES is refused
  cycle->begin_wakeup();
  for (const canproto::Frame& f : joint_frames(kPosture, 1, protocol()))
    cycle->on_frame(f, 1, sink);
  ASSERT_EQ(sink.frames().size(), 1u);
  EXPECT_EQ(sink.frames()[0].id, protocol().output_base_id);
  EXPECT_EQ(cycle->counters().results_sent, 1u);
  EXPECT_EQ(cycle->counters().indices_sent, 0u);
  EXPECT_EQ(cycle->counters().send_dropped, 1u);
}

TEST_F(Loop, ComputeTimeAboveTheDeadlineRaisesTheOverrunFlag) {
  ReceiveSetup setup;
  setup.model = shipped.model.get();
  setup.assembler = shipped.setup.assembler;
  setup.deadline_ns = 0;  // every cycle takes longer than 0 ns
  ReceiveCycle strict(setup, *exchange, shared, clock);
  BufferSink sink(8);
  strict.begin_wakeup();
  for (const canproto::Frame& f : joint_frames(kPosture, 1, protocol()))
    strict.on_frame(f, 1, sink);
  EXPECT_EQ(strict.counters().deadline_overruns, 1u);
  EXPECT_NE(shared.pending_flags.load() & canproto::kFlagDeadlineOverrun, 0);
}

// The zero-heap proof of the loop body: exactly the code the receive thread runs per wake-up and
// per frame, over 10,000 samples with LOAD/PROCESS frames, faults, and a hot reload in between,
// with ADVICE on (the tool-axis search at the shipped N on every 3rd published sample; in the
// sanitizer build, where a search costs about 25 ms, on every 100th).
#ifdef STIFFIS_SANITIZED
constexpr std::uint32_t kAdviceEvery = 100;
#else
constexpr std::uint32_t kAdviceEvery = 3;
#endif

TEST_F(Loop, LoopBodyAllocatesNothingOver10000Samples) {
  constexpr int kSamples = 10'000;  // readme-tests: zero-heap 10,000
  ReceiveSetup with_advice;
  with_advice.model = shipped.model.get();
  with_advice.assembler = shipped.setup.assembler;
  with_advice.deadline_ns = 1'000'000'000;
  with_advice.advice = shipped.setup.advice;
  with_advice.advice.enabled = true;
  with_advice.advice.every_n_cycles = kAdviceEvery;
  cycle = std::make_unique<ReceiveCycle>(with_advice, *exchange, shared, clock);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<canproto::Frame> frames;
  frames.reserve(kSamples * 3 + 1000);
  for (int i = 0; i < kSamples; ++i) {
    std::array<double, 6> q{};
    for (double& qi : q) qi = angle(random);
    for (const canproto::Frame& f : joint_frames(q, static_cast<std::uint8_t>(i), protocol())) {
      frames.push_back(f);
    }
    if (i % 100 == 0) {
      canproto::LoadMessage load;
      load.force_n = {1.0 * (i % 3), -50.0, 0.0};
      canproto::Frame f;
      (void)canproto::encode(load, protocol(), f);
      frames.push_back(f);
      f.data[7] ^= 1;  // and a corrupted copy
      frames.push_back(f);
    }
  }
  BufferSink sink(3 * kSamples);
  // A reload published before the run; adopted by the first begin_wakeup() inside the scope.
  cycle::RuleSet& spare = exchange->spare();
  spare = *shipped.rules;
  exchange->publish();

  test::AllocationScope scope;
  std::int64_t t = 0;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (i % 3 == 0) cycle->begin_wakeup();
    t += 50'000;
    cycle->on_frame(frames[i], t, sink);
    if (i % 3 == 0) cycle->record_wake_latency(10'000);
  }
  const std::size_t allocations = scope.count();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(cycle->counters().samples, static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(cycle->counters().results_sent + cycle->counters().not_published,
            static_cast<std::uint64_t>(kSamples));
  EXPECT_EQ(sink.frames().size(),
            2 * cycle->counters().results_sent + cycle->counters().advice_sent);
  // Every k-th published sample searched; most random postures have a feasible rotation.
  const node::AdviceCounters& advice = cycle->advice().counters;
  EXPECT_EQ(advice.published_samples, cycle->counters().results_sent);
  EXPECT_EQ(advice.searches, (advice.published_samples + kAdviceEvery - 1) / kAdviceEvery);
  EXPECT_EQ(advice.ready + advice.search_failed + advice.not_finite, advice.searches);
  EXPECT_EQ(cycle->counters().advice_sent, advice.ready);
  EXPECT_GT(advice.ready, advice.searches / 2);
  EXPECT_EQ(cycle->counters().rules_adopted, 1u);
  EXPECT_EQ(cycle->assembler_counters().bad_crc, 100u);
  // Forces (i % 3, -50, 0) every 100 samples: the first equals the default, the 99 others are new.
  EXPECT_EQ(cycle->pipeline_counters().load_changes, 99u);
}

// Hot reloads of rules whose answers differ: the shipped file, then its conclusions swapped
// (high <-> less), then one MF moved (stiffness "medium" centred at 600 instead of 800), then a
// broken file. Every answer from the wake-up after a reload on must equal, byte for byte, the
// pipeline run with the new rules (loaded separately), never the old ones where they differ; a
// rejected file must leave the running rules in place, including a good reload published just
// before it and not adopted yet (two SIGHUPs within one wake-up).
class Reload : public Loop {
 protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("stiffis-reload-" + std::to_string(::getpid()));
  std::vector<std::array<double, 6>> postures;
  std::unique_ptr<cycle::RuleSet> staging = std::make_unique<cycle::RuleSet>();
  std::uint8_t sequence = 0;
  std::int64_t t = 1'000'000;

  void SetUp() override {
    Loop::SetUp();
    std::filesystem::create_directories(dir);
    std::mt19937_64 random(17);
    std::uniform_real_distribution<double> angle(-3.0, 3.0);
    postures.push_back(kPosture);
    for (int i = 0; i < 60; ++i) {
      std::array<double, 6> q{};
      for (double& qi : q) qi = angle(random);
      postures.push_back(q);
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir); }

  std::string write_rules(const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  }
  static std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos;
         at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    return text;
  }
  std::unique_ptr<cycle::RuleSet> load(const std::string& path) {
    auto rules = std::make_unique<cycle::RuleSet>();
    std::string error;
    EXPECT_TRUE(load_rule_set(path, rule_bindings(shipped.config, shipped.setup), *rules, error))
        << error;
    return rules;
  }
  bool reload(const std::string& path, std::string& error) {
    return reload_rule_set(path, rule_bindings(shipped.config, shipped.setup), *staging, *exchange,
                           error);
  }
  // RESULT and INDICES of `q` under `rules`, as the loop would send them.
  std::array<canproto::Frame, 2> expected(const cycle::RuleSet& rules,
                                          const std::array<double, 6>& q, std::uint8_t seq) {
    node::JointSample sample;
    for (std::size_t j = 0; j < 6; ++j) sample.q_rad[j] = std::round(q[j] * 1e6) * 1e-6;
    sample.sequence = seq;
    auto ws = std::make_unique<cycle::Workspace>();
    cycle::Result result;
    node::ResultFrames frames;
    std::uint8_t encode_flags = 0;
    (void)node::answer_sample(*shipped.model, rules, *ws, sample, {0.0, -50.0, 0.0}, 0.05,
                              protocol(), result, frames, encode_flags);
    return {frames.result, frames.indices};
  }
  // One wake-up per sample over every posture; each answer must be `now`'s, and where `before`
  // answers differently it must not be `before`'s. Returns how many answers differed.
  int play(const cycle::RuleSet& now, const cycle::RuleSet& before, const char* phase) {
    int differing = 0;
    for (const auto& q : postures) {
      BufferSink sink(4);
      cycle->begin_wakeup();
      ++sequence;
      for (const canproto::Frame& f : joint_frames(q, sequence, protocol()))
        cycle->on_frame(f, t += 1000, sink);
      t += 2'000'000;
      const auto want = expected(now, q, sequence);
      const auto old = expected(before, q, sequence);
      if (!(want[0] == old[0] && want[1] == old[1])) ++differing;
      if (sink.frames().size() != 2u) {
        ADD_FAILURE() << phase << ": sample " << int{sequence} << " not answered";
        continue;
      }
      EXPECT_EQ(sink.frames()[0], want[0]) << phase << ": RESULT of sample " << int{sequence};
      EXPECT_EQ(sink.frames()[1], want[1]) << phase << ": INDICES of sample " << int{sequence};
    }
    std::printf("%s: %d of %zu answers differ from the previous rules\n", phase, differing,
                postures.size());
    return differing;
  }
};

// readme-tests: hot-reload
TEST_F(Reload, EveryAnswerAfterAReloadFollowsTheNewRulesAndARejectedFileKeepsThem) {
  const std::string shipped_text = read_text(kSource + "/rules/ur5e_stability.fcl");
  ASSERT_NE(shipped_text.find("THEN stability IS high"), std::string::npos);
  const std::string swapped = replace_all(
      replace_all(replace_all(shipped_text, "THEN stability IS high", "THEN stability IS @"),
                  "THEN stability IS less", "THEN stability IS high"),
      "THEN stability IS @", "THEN stability IS less");
  const std::string moved_from = "TERM medium := Gaussian 800 271.78;";
  ASSERT_NE(shipped_text.find(moved_from), std::string::npos);
  const std::string moved = replace_all(swapped, moved_from, "TERM medium := Gaussian 600 271.78;");
  const std::string conclusions_path = write_rules("conclusions.fcl", swapped);
  const std::string mf_path = write_rules("mf.fcl", moved);
  const std::string broken_path =
      write_rules("broken.fcl", "FUNCTION_BLOCK broken VAR_INPUT x : REAL");
  const auto original = load(kSource + "/rules/ur5e_stability.fcl");
  const auto conclusions = load(conclusions_path);
  const auto mf = load(mf_path);

  (void)play(*original, *original, "shipped rules");
  std::string error;
  ASSERT_TRUE(reload(conclusions_path, error)) << error;
  shared.pending_flags.store(0);
  // Each change must alter enough answers for the comparison to tell old from new (of the 61:
  // 61 with the conclusions swapped, 29 with the MF moved, 29 when going back).
  EXPECT_GE(play(*conclusions, *original, "conclusions swapped"), 50);
  EXPECT_NE(shared.pending_flags.load() & canproto::kFlagRulesReloaded, 0);
  EXPECT_EQ(cycle->counters().rules_adopted, 1u);

  ASSERT_TRUE(reload(mf_path, error)) << error;
  EXPECT_GE(play(*mf, *conclusions, "MF moved"), 20);
  EXPECT_EQ(cycle->counters().rules_adopted, 2u);

  // Rejected after the MF change was adopted: the MF rules keep answering.
  EXPECT_FALSE(reload(broken_path, error));
  EXPECT_NE(error.find("broken.fcl:1:"), std::string::npos) << error;
  (void)play(*mf, *conclusions, "after a rejected file");
  EXPECT_EQ(cycle->counters().rules_adopted, 2u);

  // A good reload not adopted yet, then a rejected one: the good one must still be adopted.
  ASSERT_TRUE(reload(conclusions_path, error)) << error;
  EXPECT_FALSE(reload(broken_path, error));
  EXPECT_GE(play(*conclusions, *mf, "good reload, then a rejected one before adoption"), 20);
  EXPECT_EQ(cycle->counters().rules_adopted, 3u);
}

TEST(RuleExchangeTest, PublishedRulesAreAdoptedOnceAndTheSpareIsNeverTheLiveSlot) {
  auto initial = std::make_unique<cycle::RuleSet>();
  initial->system.rule_count = 1;
  RuleExchange exchange(*initial);
  bool changed = true;
  const cycle::PreparedRules* live = exchange.adopt(changed);
  EXPECT_FALSE(changed);
  EXPECT_EQ(live->rules.system.rule_count, 1);
  EXPECT_EQ(live->rules.generation, 1u);
  EXPECT_TRUE(stiffis::fuzzy::is_reset_for(live->fuzzy, live->rules.system))
      << "the initial rules come prepared";

  cycle::RuleSet& a = exchange.spare();
  EXPECT_NE(&a, &live->rules);
  a.system.rule_count = 2;
  exchange.publish();
  EXPECT_EQ(exchange.published_generation(), 2u);
  live = exchange.adopt(changed);
  EXPECT_TRUE(changed);
  EXPECT_EQ(&live->rules, &a);
  EXPECT_EQ(live->rules.generation, 2u);
  EXPECT_TRUE(stiffis::fuzzy::is_reset_for(live->fuzzy, a.system))
      << "published rules are prepared before adoption";
  EXPECT_EQ(&exchange.adopt(changed)->rules, &a);
  EXPECT_FALSE(changed);

  // Publish twice before the cycle looks: the second replaces the first in the same spare slot.
  cycle::RuleSet& b = exchange.spare();
  EXPECT_NE(&b, &live->rules);
  exchange.publish();
  cycle::RuleSet& c = exchange.spare();
  EXPECT_EQ(&c, &b);  // reclaimed: the cycle never saw it
  c.system.rule_count = 4;
  exchange.publish();
  live = exchange.adopt(changed);
  EXPECT_TRUE(changed);
  EXPECT_EQ(live->rules.system.rule_count, 4);
  EXPECT_EQ(live->rules.generation, 4u);
}

// A cycle thread adopting and reading the live rule set while the reloader keeps writing the
// spare: the cycle must never see a rule set change under it (each slot is filled with one
// value throughout; a torn or in-use write shows up as a mixed slot).
TEST(RuleExchangeTest, ConcurrentReloadsNeverTouchTheLiveSlot) {
  auto initial = std::make_unique<cycle::RuleSet>();
  initial->system.rule_count = 0;
  initial->input_quantity.fill(static_cast<cycle::Quantity>(0));
  RuleExchange exchange(*initial);
  std::atomic<bool> done{false};
  std::atomic<int> torn{0};
  std::atomic<int> adoptions{0};
  std::atomic<bool> started{false};
  std::thread cycle_thread([&] {
    bool changed = false;
    started.store(true);
    while (!done.load(std::memory_order_relaxed)) {
      const cycle::PreparedRules* live = exchange.adopt(changed);
      if (changed) adoptions.fetch_add(1);
      if (!stiffis::fuzzy::is_reset_for(live->fuzzy, live->rules.system))
        torn.fetch_add(1);  // adopted unprepared
      const auto mark = live->rules.system.rule_count;
      for (int repeat = 0; repeat < 50; ++repeat) {
        for (const cycle::Quantity q : live->rules.input_quantity) {
          if (static_cast<std::uint16_t>(q) != mark % 7) torn.fetch_add(1);
        }
        if (live->rules.system.rule_count != mark) torn.fetch_add(1);
      }
    }
  });
  while (!started.load()) std::this_thread::yield();
  const auto reload = [&](std::uint16_t round) {
    cycle::RuleSet& spare = exchange.spare();
    // A count the engine's preparation accepts (publish() prepares it: <= kMaxRules).
    const auto mark = static_cast<std::uint16_t>(round % fuzzy::kMaxRules);
    spare.system.rule_count = mark;
    for (auto& q : spare.input_quantity) q = static_cast<cycle::Quantity>(mark % 7);
    exchange.publish();
  };
  std::uint16_t round = 1;
  for (; round < 3000; ++round) {
    reload(round);
    if (round % 64 == 0) std::this_thread::yield();
  }
  // On a loaded machine the cycle thread may not have run yet: keep reloading (bounded) until
  // it has adopted a few, so the test always exercises the hand-over.
  for (int wait = 0; wait < 5000 && adoptions.load() < 3; ++wait) {
    reload(++round);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  done.store(true);
  cycle_thread.join();
  EXPECT_EQ(torn.load(), 0);
  EXPECT_GT(adoptions.load(), 0);
}

// The owner keeps rewriting every field of its statistics with one value; each copy the main
// thread receives must hold one value throughout (no torn copy), copies must keep coming while
// the owner runs, and serving a request must not allocate on the owner's thread.
TEST(StatsHandoffTest, CopiesAreNeverTornAndServingAllocatesNothing) {
  struct Stats {
    std::array<std::uint64_t, 512> fields{};
  };
  StatsHandoff<Stats> handoff;
  std::atomic<bool> done{false};
  std::atomic<std::size_t> owner_allocations{0};
  std::thread owner([&] {
    Stats live;
    test::AllocationScope scope;
    for (std::uint64_t round = 1; !done.load(std::memory_order_relaxed); ++round) {
      live.fields.fill(round);
      handoff.serve([&](Stats& copy) { copy = live; });
    }
    owner_allocations.store(scope.count());
  });
  int copies = 0;
  int torn = 0;
  std::uint64_t last_round = 0;
  bool increasing = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (copies < 200 && std::chrono::steady_clock::now() < deadline) {
    ASSERT_TRUE(handoff.request());
    EXPECT_FALSE(handoff.request()) << "a second request while one is outstanding";
    const Stats* copy = nullptr;
    while ((copy = handoff.ready()) == nullptr) std::this_thread::yield();
    const std::uint64_t round = copy->fields[0];
    for (const std::uint64_t field : copy->fields) torn += field != round ? 1 : 0;
    increasing = increasing && round > last_round;
    last_round = round;
    handoff.release();
    ++copies;
  }
  done.store(true);
  owner.join();
  EXPECT_EQ(copies, 200);
  EXPECT_EQ(torn, 0);
  EXPECT_TRUE(increasing) << "each copy is made after its request";
  EXPECT_EQ(owner_allocations.load(), 0u);
}

TEST(StatsHandoffTest, NothingIsCopiedUnlessAsked) {
  StatsHandoff<int> handoff;
  int fills = 0;
  handoff.serve([&](int& copy) { copy = ++fills; });
  EXPECT_EQ(fills, 0);
  EXPECT_EQ(handoff.ready(), nullptr);
  ASSERT_TRUE(handoff.request());
  handoff.serve([&](int& copy) { copy = ++fills; });
  handoff.serve([&](int& copy) { copy = ++fills; });  // answered already: not again
  ASSERT_NE(handoff.ready(), nullptr);
  EXPECT_EQ(*handoff.ready(), 1);
  handoff.release();
  EXPECT_EQ(handoff.ready(), nullptr);
}

// The running-firmware line carries the counters an operator watches, from the same statistics
// as the summary (bad frames summed over their causes).
TEST(StatsLineTest, NamesTheWatchedCountersWithTheirValues) {
  const auto receive = std::make_unique<ReceiveStats>();
  const auto supervision = std::make_unique<SupervisionStats>();
  receive->cycle.samples = 30000;
  receive->cycle.results_sent = 29990;
  receive->assembler.bad_crc = 2;
  receive->assembler.wrong_dlc = 3;
  receive->socket.rx_overflow_drops = 7;
  receive->socket.link_down_events = 1;
  receive->answer_latency_ns.record(250'000);
  supervision->supervisor.missed_periods = 4;
  SummaryInputs in;
  in.run_seconds = 60.04;
  in.receive = receive.get();
  in.supervision = supervision.get();
  in.reloads_accepted = 2;
  char buffer[1024] = {};
  std::FILE* out = fmemopen(buffer, sizeof buffer - 1, "w");
  ASSERT_NE(out, nullptr);
  EXPECT_TRUE(write_stats_line(in, out));
  std::fclose(out);
  const std::string line(buffer);
  EXPECT_EQ(line.rfind("stiffis-firmware: stats: up 60.0 s, cycles 30000, results 29990, ", 0), 0u)
      << line;
  for (const char* item :
       {", bad_frames 5,", ", rx_overflow_drops 7,", ", link_down_events 1,", ", missed_periods 4,",
        ", reloads_accepted 2,", ", reloads_rejected 0\n", ", answer_latency_max_ns 250000,"}) {
    EXPECT_NE(line.find(item), std::string::npos) << item << " in " << line;
  }
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
}

TEST(LogRingTest, KeepsLinesInOrderAndCountsWhatDidNotFit) {
  auto ring = std::make_unique<LogRing>();
  for (std::size_t i = 0; i < LogRing::kSlots + 5; ++i) {
    const bool queued = ring->push("line %zu", i);
    EXPECT_EQ(queued, i < LogRing::kSlots);
  }
  EXPECT_EQ(ring->dropped(), 5u);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(ring->drain(out), LogRing::kSlots);
  std::rewind(out);
  char line[64];
  ASSERT_NE(std::fgets(line, sizeof line, out), nullptr);
  EXPECT_STREQ(line, "line 0\n");
  std::fclose(out);
  test::AllocationScope scope;
  EXPECT_TRUE(ring->push("after drain %d %s", 42, "ok"));
  EXPECT_EQ(scope.count(), 0u);
}

// The node's supervision writes bare lines; the firmware's log names the program before each,
// as every other line it writes, and drops (never waits) when the ring is full.
TEST(LogRingTest, AsTheNodesLogPrefixesTheProgramName) {
  auto ring = std::make_unique<LogRing>();
  RingLog log(*ring, "stiffis-firmware");
  test::AllocationScope scope;
  log.write("input fresh: joint samples arriving");
  EXPECT_EQ(scope.count(), 0u);
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  EXPECT_EQ(ring->drain(out), 1u);
  std::rewind(out);
  char line[96];
  ASSERT_NE(std::fgets(line, sizeof line, out), nullptr);
  EXPECT_STREQ(line, "stiffis-firmware: input fresh: joint samples arriving\n");
  std::fclose(out);
  for (std::size_t i = 0; i < LogRing::kSlots + 1; ++i) log.write("x");
  EXPECT_EQ(ring->dropped(), 1u);
}

class SetupErrors : public ::testing::Test {
 protected:
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("stiffis_setup_" + std::to_string(::getpid()));
  void SetUp() override { std::filesystem::create_directories(dir); }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::string setup_error(const std::string& config_text) {
    const std::string path = write("x.conf", config_text);
    const ConfigResult parsed = load_config(path);
    EXPECT_TRUE(parsed.config.has_value()) << parsed.error;
    if (!parsed.config) return parsed.error;
    CycleSetup setup;
    std::string error;
    EXPECT_FALSE(build_cycle_setup(*parsed.config, setup, error));
    const std::string prefix = dir.string() + "/";
    return error.starts_with(prefix) ? error.substr(prefix.size()) : error;
  }
};

// A load beyond the kernel's stated bound names the config line and the bound, not just
// "invalid settings".
TEST_F(SetupErrors, LoadBeyondTheKernelsBoundNamesTheLineAndTheBound) {
  const std::string error = setup_error("rule_file = r.fcl\nworking_load_n = 0 -2e6 0\n");
  EXPECT_EQ(error.rfind("x.conf:2: error: ", 0), 0u) << error;
  EXPECT_NE(error.find("|force| must be 0 or within [1e-6, 1e6] N"), std::string::npos) << error;
}

TEST_F(SetupErrors, UnknownPresetNamesTheLineAndTheChoices) {
  EXPECT_EQ(setup_error("rule_file = r.fcl\nrobot_model = ur7\n"),
            std::string("x.conf:2: error: unknown robot_model 'ur7': expected one of ") +
                kinematics::ur_preset_names());
}

TEST_F(SetupErrors, UnreadableRobotFile) {
  EXPECT_EQ(setup_error("rule_file = r.fcl\nrobot_file = none.robot\n"),
            "x.conf:2: error: cannot read robot file '" + (dir / "none.robot").string() +
                "': No such file or directory");
}

TEST_F(SetupErrors, RobotFileErrorsKeepTheirOwnFileAndLine) {
  write("bad.robot", "stiffis-robot 1\nname arm\nlength-unit m\nangle-unit deg\njoint 1 0 x\n");
  const std::string error = setup_error("rule_file = r.fcl\nrobot_file = bad.robot\n");
  EXPECT_TRUE(error.starts_with("bad.robot:5:")) << error;
}

TEST_F(SetupErrors, JointStiffnessOverrideIsApplied) {
  const std::string path =
      write("ok.conf", "rule_file = r.fcl\njoint_stiffness_nm_per_rad = 1 2 3 4 5 6\n");
  const ConfigResult parsed = load_config(path);
  ASSERT_TRUE(parsed.config.has_value()) << parsed.error;
  CycleSetup setup;
  std::string error;
  ASSERT_TRUE(build_cycle_setup(*parsed.config, setup, error)) << error;
  EXPECT_EQ(setup.settings.robot.joints[5].stiffness_nm_per_rad, 6.0);
  EXPECT_EQ(setup.settings.robot.joints[0].stiffness_nm_per_rad, 1.0);
}

TEST_F(SetupErrors, RuleFileProblemsAreReportedCompilerStyle) {
  ShippedSetup shipped;
  const RuleBindings bindings = rule_bindings(shipped.config, shipped.setup);
  auto rules = std::make_unique<cycle::RuleSet>();
  std::string error;

  const std::string missing = (dir / "missing.fcl").string();
  EXPECT_FALSE(load_rule_set(missing, bindings, *rules, error));
  EXPECT_EQ(error, missing + ": error: cannot read rule file: No such file or directory");

  const std::string broken = write("broken.fcl", "FUNCTION_BLOCK x\nVAR_INPUT\n  a : REAL\n");
  EXPECT_FALSE(load_rule_set(broken, bindings, *rules, error));
  EXPECT_TRUE(error.starts_with(broken + ":")) << error;
  EXPECT_NE(error.find(": error: "), std::string::npos) << error;
  // FILE:LINE:COL: the line and the column are numbers.
  const std::string rest = error.substr(broken.size() + 1);
  EXPECT_GT(std::stoi(rest), 0) << error;
  EXPECT_GT(std::stoi(rest.substr(rest.find(':') + 1)), 0) << error;

  // Loads, but an input has no binding: reported at that input's declaration.
  std::ostringstream contents;
  contents << std::ifstream(shipped.config.rule_file).rdbuf();
  const std::string text = contents.str();
  const std::string renamed_text = [&] {
    std::string t = text;
    for (auto at = t.find("damping"); at != std::string::npos; at = t.find("damping", at + 8)) {
      t.replace(at, 7, "dampin2");
    }
    return t;
  }();
  const std::string renamed = write("renamed.fcl", renamed_text);
  EXPECT_FALSE(load_rule_set(renamed, bindings, *rules, error));
  EXPECT_NE(error.find("error: input.damping is bound, but the rule file has no input 'damping'"),
            std::string::npos)
      << error;
}

}  // namespace
}  // namespace stiffis::firmware
