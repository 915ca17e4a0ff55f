// The cycle pipeline against its parts called directly: for the same joints, latched load and
// damping, process() must give exactly (bit for bit: same code, same order, no tolerance) what
// stiffness::compute() followed by fuzzy::evaluate() give; and its states (ok / singular / no
// rule fired / fault) and clamp flag follow the engine and kernel verdicts. The mapping to the
// wire and the zero-heap per-frame path are the node's (tests/node/answer_test.cpp).
// readme-tests: hot-reload
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <stiffis/cycle/pipeline.h>
#include <stiffis/fuzzy/membership.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/text/bind_error.h>

namespace stiffis::cycle {
namespace {

// Rule consequent for levels s, d, p in {0, 1, 2}: stability rises with stiffness and falls with
// deformation and damping (the study's stated trends).
const char* consequent(int s, int d, int p) {
  const int score = 2 * s - d - p;
  if (score >= 2) return "high";
  if (score >= 0) return "moderate";
  return "less";
}

// A Mamdani system shaped like the shipped one (three Gaussian inputs over the study's
// universes, triangular output, all 27 combinations), written here so the test does not depend
// on the shipped file's exact content.
std::string full_rules_fcl() {
  const char* level[] = {"low", "medium", "high"};
  std::string rules;
  int n = 1;
  for (int s = 0; s < 3; ++s) {
    for (int d = 0; d < 3; ++d) {
      for (int p = 0; p < 3; ++p) {
        rules += "  RULE " + std::to_string(n++) + " : IF stiffness IS " + level[s] +
                 " AND deformation IS " + level[d] + " AND damping IS " + level[p] +
                 " THEN stability IS " + consequent(s, d, p) + ";\n";
      }
    }
  }
  return "FUNCTION_BLOCK test\n"
         "VAR_INPUT stiffness : REAL; deformation : REAL; damping : REAL; END_VAR\n"
         "VAR_OUTPUT stability : REAL; END_VAR\n"
         "FUZZIFY stiffness RANGE := (0 .. 1600); TERM low := Gaussian 0 271.78;\n"
         "  TERM medium := Gaussian 800 271.78; TERM high := Gaussian 1600 271.78; END_FUZZIFY\n"
         "FUZZIFY deformation RANGE := (0 .. 0.06); TERM low := Gaussian 0 0.010192;\n"
         "  TERM medium := Gaussian 0.03 0.010192; TERM high := Gaussian 0.06 0.010192;\n"
         "END_FUZZIFY\n"
         "FUZZIFY damping RANGE := (0.027 .. 0.07); TERM low := Gaussian 0.027 0.0073042;\n"
         "  TERM medium := Gaussian 0.0485 0.0073042; TERM high := Gaussian 0.07 0.0073042;\n"
         "END_FUZZIFY\n"
         "DEFUZZIFY stability RANGE := (0.0361 .. 32.61);\n"
         "  TERM less := Triangle -12.99346 0.0361 13.06566;\n"
         "  TERM moderate := Triangle 3.29349 16.32305 29.35261;\n"
         "  TERM high := Triangle 19.58044 32.61 45.63956;\n"
         "  METHOD : COG; DEFAULT := 1.5;\n"
         "END_DEFUZZIFY\n"
         "RULEBLOCK main AND : MIN; ACT : MIN; ACCU : MAX;\n" +
         rules + "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
}

// Only "stiffness high" fires anything: below 9000 N/mm no rule fires.
const char* kSparseRulesFcl =
    "FUNCTION_BLOCK sparse\n"
    "VAR_INPUT stiffness : REAL; END_VAR\n"
    "VAR_OUTPUT score : REAL; END_VAR\n"
    "FUZZIFY stiffness RANGE := (0 .. 10000); TERM high := Triangle 9000 10000 11000;\n"
    "END_FUZZIFY\n"
    "DEFUZZIFY score RANGE := (0 .. 30);\n"
    "  TERM a := Triangle 0 5 10; TERM b := Triangle 10 15 20; TERM c := Triangle 20 25 30;\n"
    "  METHOD : COG; DEFAULT := 2.5;\n"
    "END_DEFUZZIFY\n"
    "RULEBLOCK main AND : MIN; ACT : MIN; ACCU : MAX;\n"
    "  RULE 1 : IF stiffness IS high THEN score IS c;\n"
    "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";

void replace_all(std::string& text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

const Binding kDefaultBindings[] = {
    {"stiffness", Quantity::kWorkingStiffness},
    {"deformation", Quantity::kDeformation},
    {"damping", Quantity::kDamping},
};

std::unique_ptr<RuleSet> load_rules(const std::string& fcl, std::span<const Binding> bindings,
                                    std::string_view output, std::uint32_t generation = 1) {
  auto rules = std::make_unique<RuleSet>();
  fuzzy::Diagnostic error;
  EXPECT_TRUE(ruleformat::load_fcl(fcl, rules->system, error)) << error.message();
  BindReport report;
  EXPECT_TRUE(bind_rules(bindings, output, *rules, report)) << static_cast<int>(report.error);
  rules->generation = generation;
  return rules;
}

Settings ur5e_settings() {
  Settings settings;
  settings.robot = *kinematics::find_ur_preset("ur5e");
  return settings;
}

std::unique_ptr<Model> prepared(const Settings& settings) {
  auto model = std::make_unique<Model>();
  EXPECT_EQ(prepare(settings, *model), SetupError::kNone);
  return model;
}

kinematics::JointVector sample_of(const std::array<double, 6>& q) {
  kinematics::JointVector v;
  for (int j = 0; j < 6; ++j) v[j] = q[static_cast<std::size_t>(j)];
  return v;
}

constexpr double kDeg = M_PI / 180.0;
// The study's posture 3 (degrees), a regular posture. (Posture 1, q3 = -2.26 deg, is within the
// kernel's elbow-singularity band |sin q3| < 0.05.)
const std::array<double, 6> kPosture = {-3.47 * kDeg, 38.67 * kDeg, 12.19 * kDeg,
                                        48.79 * kDeg, 25.62 * kDeg, -5.29 * kDeg};

class Pipeline : public ::testing::Test {
 protected:
  std::unique_ptr<Model> model = prepared(ur5e_settings());
  std::unique_ptr<RuleSet> rules = load_rules(full_rules_fcl(), kDefaultBindings, "stability");
  std::unique_ptr<Workspace> ws = std::make_unique<Workspace>();
  Result result;
};

TEST_F(Pipeline, EqualsKernelAndEngineCalledDirectly) {
  // The same parts, driven by hand, over random postures, loads and damping values.
  auto direct_kernel = std::make_unique<stiffness::Model>();
  auto direct_kernel_ws = std::make_unique<stiffness::Workspace>();
  auto direct_out = std::make_unique<stiffness::Output>();
  auto direct_fuzzy = std::make_unique<fuzzy::Workspace>();
  fuzzy::reset(rules->system, *direct_fuzzy);

  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> force(-80.0, 80.0);
  std::uniform_real_distribution<double> damping(0.02, 0.08);
  std::array<double, 3> load{0.0, -50.0, 0.0};
  int published = 0;
  int singular = 0;
  for (int i = 0; i < 2000; ++i) {
    if (i % 250 == 0 && i > 0) load = {force(random), force(random), force(random)};
    const double zeta = damping(random);
    std::array<double, 6> q{};
    for (double& qi : q) qi = angle(random);
    const auto status = process(*model, *rules, *ws, sample_of(q), load, zeta, result);
    ASSERT_EQ(status, CycleStatus::kPublished) << i;

    stiffness::Settings settings = model->settings.kernel;
    settings.working_wrench.head<3>() = kinematics::Vector3(load[0], load[1], load[2]);
    ASSERT_EQ(stiffness::prepare_model(model->settings.robot, settings, *direct_kernel).robot.error,
              kinematics::ModelError::kNone);
    kinematics::JointVector qv;
    for (int j = 0; j < 6; ++j) qv[j] = q[static_cast<std::size_t>(j)];
    const stiffness::Status kernel_status =
        stiffness::compute(*direct_kernel, *direct_kernel_ws, qv, *direct_out);
    const std::array<fuzzy::Scalar, 3> inputs = {direct_out->working_stiffness_n_per_mm,
                                                 direct_out->deflection_mm, zeta};
    std::array<fuzzy::Scalar, 1> outputs{};
    ASSERT_EQ(fuzzy::evaluate(rules->system, *direct_fuzzy, inputs, outputs),
              fuzzy::EvalStatus::kOk);

    EXPECT_EQ(result.kernel_status, kernel_status);
    EXPECT_EQ(result.working_stiffness_n_per_mm, direct_out->working_stiffness_n_per_mm);
    EXPECT_EQ(result.deformation_um, direct_out->deflection_mm * 1000.0);
    EXPECT_EQ(result.normal_stiffness_n_per_mm, direct_out->normal_stiffness_n_per_mm);
    EXPECT_EQ(result.min_stiffness_n_per_mm, direct_out->min_stiffness_n_per_mm);
    EXPECT_EQ(result.condition_number, direct_out->condition_number);
    EXPECT_EQ(result.fuzzy_inputs[0], inputs[0]);
    EXPECT_EQ(result.fuzzy_inputs[1], inputs[1]);
    EXPECT_EQ(result.fuzzy_inputs[2], inputs[2]);
    EXPECT_EQ(result.stability, outputs[0]);
    const int dominant = fuzzy::dominant_term(rules->system.outputs[0], rules->system, outputs[0]);
    EXPECT_EQ(static_cast<int>(result.stability_class), dominant);  // terms are less/moderate/high
    const bool clamped =
        (direct_fuzzy->report().input_flags[0] | direct_fuzzy->report().input_flags[1] |
         direct_fuzzy->report().input_flags[2]) &
        fuzzy::kInputClamped;
    EXPECT_EQ(result.inputs_clamped, clamped);
    const State expected_state =
        kernel_status == stiffness::Status::kNearSingular                      ? State::kSingular
        : (direct_fuzzy->report().output_flags[0] & fuzzy::kOutputNoRuleFired) ? State::kNoRuleFired
                                                                               : State::kOk;
    EXPECT_EQ(result.state, expected_state);
    ++published;
    if (result.state == State::kSingular) ++singular;
  }
  EXPECT_EQ(ws->counters.published, static_cast<std::uint32_t>(published));
  EXPECT_EQ(ws->counters.singular, static_cast<std::uint32_t>(singular));
  EXPECT_EQ(ws->counters.load_changes, 7u);  // the load changed 7 times after the first
}

TEST_F(Pipeline, StudyPostureGivesTheDefaultLoadAnswer) {
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  EXPECT_EQ(result.state, State::kOk);
  EXPECT_EQ(result.kernel_status, stiffness::Status::kOk);
  // Working stiffness = |F| / |dp| with |F| = 50 N: the two RESULT fields agree.
  EXPECT_NEAR(result.working_stiffness_n_per_mm * result.deformation_um / 1000.0, 50.0, 1e-9);
  EXPECT_GT(result.working_stiffness_n_per_mm, 100.0);
  EXPECT_GE(result.stability, 0.0361);
  EXPECT_LE(result.stability, 32.61);
  EXPECT_EQ(result.fuzzy_inputs[2], 0.05);
}

TEST_F(Pipeline, SingularPostureIsPublishedFiniteAndFlagged) {
  // q3 = 0: the elbow is stretched (det J = 0).
  const std::array<double, 6> q = {0.1, -1.0, 0.0, -1.2, 1.0, 0.3};
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  EXPECT_EQ(result.kernel_status, stiffness::Status::kNearSingular);
  EXPECT_EQ(result.state, State::kSingular);
  EXPECT_TRUE(std::isfinite(result.working_stiffness_n_per_mm));
  EXPECT_TRUE(std::isfinite(result.deformation_um));
  EXPECT_TRUE(std::isfinite(result.stability));
  EXPECT_TRUE(std::isfinite(result.condition_number));
  EXPECT_EQ(ws->counters.singular, 1u);
}

TEST_F(Pipeline, NoRuleFiredStateAndDefaultValue) {
  const Binding bindings[] = {{"stiffness", Quantity::kWorkingStiffness}};
  const auto sparse = load_rules(kSparseRulesFcl, bindings, "score");
  // A UR5e is of order 1e3 N/mm at the flange: far below the 9000 N/mm where "high" starts.
  ASSERT_EQ(process(*model, *sparse, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  ASSERT_LT(result.fuzzy_inputs[0], 9000.0);
  EXPECT_EQ(result.state, State::kNoRuleFired);
  EXPECT_EQ(result.stability, 2.5);                          // DEFAULT := 2.5
  EXPECT_EQ(result.stability_class, StabilityClass::kLess);  // term a (first of three) at 2.5
  EXPECT_EQ(ws->counters.no_rule_fired, 1u);
}

TEST_F(Pipeline, ClampedInputRaisesTheFlag) {
  // Damping 0.2 is outside the rules' universe [0.027, 0.07].
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.2, result),
            CycleStatus::kPublished);
  EXPECT_TRUE(result.inputs_clamped);
  EXPECT_EQ(ws->counters.inputs_clamped, 1u);
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  EXPECT_FALSE(result.inputs_clamped);
}

TEST_F(Pipeline, RejectedJointsPublishNothing) {
  Settings limited = ur5e_settings();
  limited.robot.joints[0].max_rad = 0.5;
  const auto narrow = prepared(limited);
  std::array<double, 6> q = kPosture;
  q[0] = 1.0;
  EXPECT_EQ(process(*narrow, *rules, *ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kJointsRejected);
  EXPECT_EQ(result.state, State::kFault);
  EXPECT_EQ(result.kernel_status, stiffness::Status::kRejectedOutOfLimits);
  q[0] = std::nan("");
  EXPECT_EQ(process(*model, *rules, *ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kJointsRejected);
  EXPECT_EQ(result.kernel_status, stiffness::Status::kRejectedNotFinite);
  EXPECT_EQ(ws->counters.joints_rejected, 2u);
}

TEST_F(Pipeline, NonFiniteLoadOrDampingIsAFault) {
  EXPECT_EQ(process(*model, *rules, *ws, sample_of(kPosture),
                    {0.0, std::numeric_limits<double>::infinity(), 0.0}, 0.05, result),
            CycleStatus::kLoadRejected);
  EXPECT_EQ(result.state, State::kFault);
  EXPECT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0},
                    std::numeric_limits<double>::quiet_NaN(), result),
            CycleStatus::kLoadRejected);
  EXPECT_EQ(ws->counters.load_rejected, 2u);
}

TEST_F(Pipeline, LatchedLoadChangesTheAnswer) {
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  const double deformation_50 = result.deformation_um;
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -100.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  // Linear model: twice the force, twice the deflection, the same working stiffness.
  EXPECT_NEAR(result.deformation_um, 2.0 * deformation_50, 1e-9 * deformation_50);
  EXPECT_EQ(ws->counters.load_changes, 1u);
}

TEST_F(Pipeline, NewRuleSetResetsTheEngineState) {
  const auto second = load_rules(full_rules_fcl(), kDefaultBindings, "stability", 2);
  ASSERT_EQ(process(*model, *rules, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  const double first_answer = result.stability;
  ASSERT_EQ(process(*model, *second, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  EXPECT_EQ(result.stability, first_answer);  // same rules, same answer
  EXPECT_EQ(ws->rules, second.get());
  // The same slot reloaded in place (new generation) is noticed too.
  second->generation = 3;
  ASSERT_EQ(process(*model, *second, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
  EXPECT_EQ(ws->rules_generation, 3u);
  EXPECT_EQ(ws->counters.rule_changes, 2u);
}

// Rules whose answers differ, swapped between calls on one Workspace: conclusions changed
// (high <-> less), an output MF moved (its samples are cached by the engine's reset()), an input
// MF moved; the last two also reloaded in place (same slot, new generation). Every answer must
// equal, bit for bit, that of a Workspace that never saw another rule set, and differ from the
// old rules' answer: a cache kept from the old rules would mix the two.
TEST_F(Pipeline, DifferentRulesAreFollowedExactlyFromTheFirstCallOn) {
  std::string conclusions = full_rules_fcl();
  replace_all(conclusions, "THEN stability IS high", "THEN stability IS @");
  replace_all(conclusions, "THEN stability IS less", "THEN stability IS high");
  replace_all(conclusions, "THEN stability IS @", "THEN stability IS less");
  std::string output_mf = full_rules_fcl();
  replace_all(output_mf, "TERM moderate := Triangle 3.29349 16.32305 29.35261",
              "TERM moderate := Triangle 3.29349 10.0 29.35261");
  std::string input_mf = full_rules_fcl();
  replace_all(input_mf, "TERM medium := Gaussian 800 271.78",
              "TERM medium := Gaussian 1100 271.78");
  ASSERT_NE(conclusions, full_rules_fcl());
  ASSERT_NE(output_mf, full_rules_fcl());
  ASSERT_NE(input_mf, full_rules_fcl());
  const std::array<std::unique_ptr<RuleSet>, 4> sets{
      load_rules(full_rules_fcl(), kDefaultBindings, "stability", 1),
      load_rules(conclusions, kDefaultBindings, "stability", 2),
      load_rules(output_mf, kDefaultBindings, "stability", 3),
      load_rules(input_mf, kDefaultBindings, "stability", 4)};
  std::mt19937_64 random(23);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<std::array<double, 6>> postures{kPosture};
  for (int i = 0; i < 20; ++i) {
    std::array<double, 6> q{};
    for (double& qi : q) qi = angle(random);
    postures.push_back(q);
  }
  // The answer of rule set k to posture p from a Workspace that only ever saw rule set k.
  const auto reference = [&](std::size_t k, const std::array<double, 6>& q) {
    auto fresh = std::make_unique<Workspace>();
    Result r;
    EXPECT_EQ(process(*model, *sets[k], *fresh, sample_of(q), {0.0, -50.0, 0.0}, 0.05, r),
              CycleStatus::kPublished);
    return r;
  };
  // One more slot, reloaded in place (same address, the next generation, other content).
  const auto slot = std::make_unique<RuleSet>(*sets[0]);
  RuleSet& in_place = *slot;
  const std::array<std::pair<const RuleSet*, std::size_t>, 8> order{{{sets[0].get(), 0},
                                                                     {sets[1].get(), 1},
                                                                     {sets[2].get(), 2},
                                                                     {sets[3].get(), 3},
                                                                     {&in_place, 1},
                                                                     {&in_place, 2},
                                                                     {&in_place, 3},
                                                                     {sets[0].get(), 0}}};
  std::uint32_t generation = 10;
  std::size_t previous = 0;
  for (std::size_t step = 0; step < order.size(); ++step) {
    const std::size_t k = order[step].second;
    if (order[step].first == &in_place) {
      in_place = *sets[k];
      in_place.generation = ++generation;
    }
    int differing = 0;
    for (const auto& q : postures) {
      ASSERT_EQ(
          process(*model, *order[step].first, *ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, result),
          CycleStatus::kPublished);
      const Result want = reference(k, q);
      EXPECT_EQ(result.stability, want.stability) << "step " << step << ", rules " << k;
      EXPECT_EQ(result.stability_class, want.stability_class) << "step " << step;
      EXPECT_EQ(result.state, want.state) << "step " << step;
      if (step > 0 && reference(previous, q).stability != want.stability) ++differing;
    }
    // Every change moves most answers (measured: 21 of 21 at each step, 17 going back to the
    // first rules), so equality with the new rules is not equality with the old ones.
    if (step > 0) {
      std::printf("step %zu (rules %zu): %d of %zu answers differ from the previous rules\n", step,
                  k, differing, postures.size());
      EXPECT_GE(differing, 15) << "step " << step;
    }
    previous = k;
  }
}

// Rules prepared off the cycle (the firmware's hot reload): switching between prepared rule sets
// on one Workspace gives, bit for bit, the answers of the plain path, with no engine preparation
// in the cycle; rules whose engine memory was not prepared for them are refused, never used.
TEST_F(Pipeline, PreparedRulesAnswerAsThePlainPathAndUnpreparedOnesAreRefused) {
  std::string conclusions = full_rules_fcl();
  replace_all(conclusions, "THEN stability IS high", "THEN stability IS @");
  replace_all(conclusions, "THEN stability IS less", "THEN stability IS high");
  replace_all(conclusions, "THEN stability IS @", "THEN stability IS less");
  const auto sets = std::make_unique<PreparedRules[]>(2);
  sets[0].rules = *rules;
  sets[1].rules = *load_rules(conclusions, kDefaultBindings, "stability", 2);
  for (std::size_t k = 0; k < 2; ++k) prepare_rules(sets[k]);
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  int differing = 0;
  for (int i = 0; i < 200; ++i) {
    std::array<double, 6> q{};
    for (double& qi : q) qi = angle(random);
    const std::size_t k = static_cast<std::size_t>(i % 2);
    const auto reference_ws = std::make_unique<Workspace>();
    Result want;
    const CycleStatus want_status =
        process(*model, sets[k].rules, *reference_ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, want);
    ASSERT_EQ(process(*model, sets[k], *ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05, result),
              want_status);
    EXPECT_EQ(result.stability, want.stability) << "sample " << i;
    EXPECT_EQ(result.state, want.state) << "sample " << i;
    EXPECT_EQ(result.stability_class, want.stability_class) << "sample " << i;
    Result other;
    (void)process(*model, sets[1 - k].rules, *reference_ws, sample_of(q), {0.0, -50.0, 0.0}, 0.05,
                  other);
    differing += other.stability != want.stability ? 1 : 0;
  }
  EXPECT_GE(differing, 150) << "the two rule sets must answer differently";
  EXPECT_EQ(ws->counters.rule_changes, 199u);

  // A copy refers to its source's preparation until prepared itself.
  const auto copy = std::make_unique<PreparedRules>(sets[0]);
  const std::uint32_t faults = ws->counters.engine_faults;
  EXPECT_EQ(process(*model, *copy, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kEngineFault);
  EXPECT_EQ(result.state, State::kFault);
  EXPECT_EQ(ws->counters.engine_faults, faults + 1);
  prepare_rules(*copy);
  EXPECT_EQ(process(*model, *copy, *ws, sample_of(kPosture), {0.0, -50.0, 0.0}, 0.05, result),
            CycleStatus::kPublished);
}

TEST_F(Pipeline, StabilityClassIsTheDominantTermAtTheCrispValue) {
  EXPECT_EQ(stability_class(*rules, 0.0361), StabilityClass::kLess);
  EXPECT_EQ(stability_class(*rules, 16.32305), StabilityClass::kModerate);
  EXPECT_EQ(stability_class(*rules, 32.61), StabilityClass::kHigh);
  // Where less and moderate cross (between their peaks), the nearer peak wins.
  EXPECT_EQ(stability_class(*rules, 7.0), StabilityClass::kLess);
  EXPECT_EQ(stability_class(*rules, 10.0), StabilityClass::kModerate);
}

TEST(PipelineSetup, RefusesBadSettings) {
  auto model = std::make_unique<Model>();
  Settings settings = ur5e_settings();
  settings.default_damping_ratio = -0.1;
  EXPECT_EQ(prepare(settings, *model), SetupError::kDampingInvalid);
  settings = ur5e_settings();
  settings.robot.joints[2].stiffness_nm_per_rad = 0.0;
  EXPECT_EQ(prepare(settings, *model), SetupError::kRobotInvalid);
  EXPECT_EQ(model->robot_check.error, kinematics::ModelError::kStiffnessOutOfRange);
  EXPECT_EQ(model->robot_check.joint, 3);
  settings = ur5e_settings();
  settings.kernel.surface_normal.setZero();
  EXPECT_EQ(prepare(settings, *model), SetupError::kSettingsInvalid);
}

TEST(RuleBinding, EachErrorNamesWhatIsWrong) {
  char message[256];
  auto rules = std::make_unique<RuleSet>();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(ruleformat::load_fcl(full_rules_fcl(), rules->system, error));
  BindReport report;

  const Binding unknown[] = {{"stiffness", Quantity::kWorkingStiffness},
                             {"deformation", Quantity::kDeformation},
                             {"pressure", Quantity::kDamping}};
  EXPECT_FALSE(bind_rules(unknown, "stability", *rules, report));
  EXPECT_EQ(report.error, BindError::kUnknownInput);
  format_bind_error(report, unknown, "stability", *rules, message, sizeof message);
  EXPECT_STREQ(message, "input.pressure is bound, but the rule file has no input 'pressure'");

  const Binding missing[] = {{"stiffness", Quantity::kWorkingStiffness},
                             {"deformation", Quantity::kDeformation}};
  EXPECT_FALSE(bind_rules(missing, "stability", *rules, report));
  EXPECT_EQ(report.error, BindError::kUnboundInput);
  format_bind_error(report, missing, "stability", *rules, message, sizeof message);
  EXPECT_STREQ(message,
               "rule file input 'damping' is not bound to a quantity (add input.damping = "
               "QUANTITY to the config)");

  const Binding twice[] = {{"stiffness", Quantity::kWorkingStiffness},
                           {"STIFFNESS", Quantity::kNormalStiffness}};
  EXPECT_FALSE(bind_rules(twice, "stability", *rules, report));
  EXPECT_EQ(report.error, BindError::kDuplicateBinding);
  format_bind_error(report, twice, "stability", *rules, message, sizeof message);
  EXPECT_STREQ(message, "rule file input 'STIFFNESS' is bound twice");

  EXPECT_FALSE(bind_rules(kDefaultBindings, "score", *rules, report));
  EXPECT_EQ(report.error, BindError::kUnknownOutput);
  format_bind_error(report, kDefaultBindings, "score", *rules, message, sizeof message);
  EXPECT_STREQ(message, "the rule file has no output 'score' (set stability_output)");

  // Four output terms with other names: no class mapping is possible.
  std::string four = full_rules_fcl();
  four.replace(four.find("METHOD : COG;"), 0, "TERM extra := Triangle 30 31 32; ");
  replace_all(four, "TERM less", "TERM worst");
  replace_all(four, "stability IS less", "stability IS worst");
  ASSERT_TRUE(ruleformat::load_fcl(four, rules->system, error)) << error.message();
  EXPECT_FALSE(bind_rules(kDefaultBindings, "stability", *rules, report));
  EXPECT_EQ(report.error, BindError::kNoStabilityClasses);
}

// kSparseRulesFcl with its score terms a, b, c renamed high, medium, LOW.
std::string with_class_names(std::string text) {
  text.replace(text.find("TERM a"), 6, "TERM high");
  text.replace(text.find("TERM b"), 6, "TERM medium");
  text.replace(text.find("TERM c"), 6, "TERM LOW");
  text.replace(text.find("score IS c"), 10, "score IS LOW");
  return text;
}

void expect_classes(const RuleSet& rules, StabilityClass first, StabilityClass second,
                    StabilityClass third) {
  EXPECT_EQ(rules.term_class[0], first);
  EXPECT_EQ(rules.term_class[1], second);
  EXPECT_EQ(rules.term_class[2], third);
}

TEST(RuleBinding, ClassesByNameOrByCentroidNeverByDeclarationOrder) {
  using enum StabilityClass;
  const Binding bindings[] = {{"stiffness", Quantity::kWorkingStiffness}};
  // Terms named a/b/c, declared lowest first: by centroid, lowest is less.
  expect_classes(*load_rules(kSparseRulesFcl, bindings, "score"), kLess, kModerate, kHigh);
  // Issue 9 item 6: the same terms declared highest first mapped term 0 to less (inverted).
  std::string reversed = kSparseRulesFcl;
  reversed.replace(reversed.find("TERM a := Triangle 0 5 10"), 25, "TERM a := Triangle 20 25 30");
  reversed.replace(reversed.find("TERM c := Triangle 20 25 30"), 27, "TERM c := Triangle 0 5 10");
  expect_classes(*load_rules(reversed, bindings, "score"), kHigh, kModerate, kLess);
  // Named terms declared highest first, each where its name says: by name.
  expect_classes(*load_rules(with_class_names(reversed), bindings, "score"), kHigh, kModerate,
                 kLess);
}

TEST(RuleBinding, NamesThatContradictTheCentroidsAreRefused) {
  const Binding bindings[] = {{"stiffness", Quantity::kWorkingStiffness}};
  // "high" is the lowest term, "LOW" the highest: accepted before, publishing inverted classes.
  const std::string text = with_class_names(kSparseRulesFcl);
  auto rules = std::make_unique<RuleSet>();
  fuzzy::Diagnostic error;
  ASSERT_TRUE(ruleformat::load_fcl(text, rules->system, error)) << error.message();
  BindReport report;
  EXPECT_FALSE(bind_rules(bindings, "score", *rules, report));
  EXPECT_EQ(report.error, BindError::kClassOrderDisagrees);
  char message[256];
  format_bind_error(report, bindings, "score", *rules, message, sizeof message);
  EXPECT_STREQ(message,
               "output 'score': its term names (less/moderate/high) do not rise with the terms' "
               "centroids, so STATUS would publish inverted classes");
  // Three unnamed terms at one centroid cannot be ranked.
  std::string same = kSparseRulesFcl;
  replace_all(same, "Triangle 10 15 20", "Triangle 0 5 10");
  ASSERT_TRUE(ruleformat::load_fcl(same, rules->system, error)) << error.message();
  EXPECT_FALSE(bind_rules(bindings, "score", *rules, report));
  EXPECT_EQ(report.error, BindError::kNoStabilityClasses);
}

// Issue 9 item 5: what `check` warns about, the firmware refuses: no rules at all, and a DEFAULT
// outside its output's range (every output, not only the stability one), at and past each end.
TEST(RuleBinding, NoRulesAndADefaultOutsideTheRangeAreRefused) {
  const Binding bindings[] = {{"stiffness", Quantity::kWorkingStiffness}};
  auto rules = std::make_unique<RuleSet>();
  fuzzy::Diagnostic error;
  BindReport report;
  char message[256];
  std::string none = kSparseRulesFcl;
  none.erase(none.find("  RULE 1"), none.find("END_RULEBLOCK") - none.find("  RULE 1"));
  ASSERT_TRUE(ruleformat::load_fcl(none, rules->system, error)) << error.message();
  ASSERT_EQ(rules->system.rule_count, 0);
  EXPECT_FALSE(bind_rules(bindings, "score", *rules, report));
  EXPECT_EQ(report.error, BindError::kNoRules);
  format_bind_error(report, bindings, "score", *rules, message, sizeof message);
  EXPECT_STREQ(message, "the rule file has no rules: every answer would be the default");

  for (const char* value : {"-0.5", "30.000001", "1e300"}) {
    std::string text = kSparseRulesFcl;
    text.replace(text.find("DEFAULT := 2.5"), 14, std::string("DEFAULT := ") + value);
    ASSERT_TRUE(ruleformat::load_fcl(text, rules->system, error)) << error.message();
    EXPECT_FALSE(bind_rules(bindings, "score", *rules, report)) << value;
    EXPECT_EQ(report.error, BindError::kDefaultOutsideRange) << value;
    EXPECT_EQ(report.output, 0);
  }
  format_bind_error(report, bindings, "score", *rules, message, sizeof message);
  EXPECT_STREQ(message,
               "output 'score': DEFAULT 1.0000000000000001e+300 is outside its range [0, 30]");
  for (const char* value : {"0", "30"}) {
    std::string text = kSparseRulesFcl;
    text.replace(text.find("DEFAULT := 2.5"), 14, std::string("DEFAULT := ") + value);
    EXPECT_TRUE(load_rules(text, bindings, "score") != nullptr) << value;
  }
}

}  // namespace
}  // namespace stiffis::cycle
