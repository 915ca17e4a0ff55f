#include "workloads.h"

#include <fl/Headers.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include <stiffis/canproto/messages.h>
#include <stiffis/cycle/pipeline.h>
#include <stiffis/cycle/rule_set.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/kinematics/forward_kinematics.h>
#include <stiffis/kinematics/robot_file.h>
#include <stiffis/kinematics/ur_inverse_kinematics.h>
#include <stiffis/kinematics/ur_presets.h>
#include <stiffis/node/advice.h>
#include <stiffis/node/answer.h>
#include <stiffis/node/sample_assembler.h>
#include <stiffis/planner/path_plan.h>
#include <stiffis/planner/tool_axis_search.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/stiffness/kernel.h>

namespace stiffis::bench {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string source_path(const char* relative) {
  return std::string(STIFFIS_SOURCE_DIR) + "/" + relative;
}

// ---- Fuzzy systems ------------------------------------------------------------------------

// 100 rules, or as many as the engine's capacity holds (64 by default).
std::size_t wide_rule_count() {
  return std::min<std::size_t>(100, fuzzy::kMaxRules);
}

// A shape with more inputs and terms than the shipped one: 4 inputs x 5 triangles, 7 output
// triangles, rules ANDing four terms. Rule keywords are lower case because fuzzylite's FCL
// importer drops upper-case rules (while reporting success).
std::string wide_system_fcl() {
  std::ostringstream f;
  f << "FUNCTION_BLOCK wide\nVAR_INPUT\n";
  for (int i = 0; i < 4; ++i) f << "  x" << i << " : REAL;\n";
  f << "END_VAR\nVAR_OUTPUT\n  z : REAL;\nEND_VAR\n";
  for (int i = 0; i < 4; ++i) {
    f << "FUZZIFY x" << i << "\n  RANGE := (0 .. 1);\n";
    for (int t = 0; t < 5; ++t) {
      const double c = 0.25 * t;
      f << "  TERM t" << t << " := Triangle " << c - 0.25 << " " << c << " " << c + 0.25 << ";\n";
    }
    f << "END_FUZZIFY\n";
  }
  f << "DEFUZZIFY z\n  RANGE := (0 .. 1);\n";
  for (int t = 0; t < 7; ++t) {
    const double c = t / 6.0;
    f << "  TERM o" << t << " := Triangle " << c - 1 / 6.0 << " " << c << " " << c + 1 / 6.0
      << ";\n";
  }
  f << "  METHOD : COG;\n  ACCU : MAX;\n  DEFAULT := 0.5;\nEND_DEFUZZIFY\n";
  f << "RULEBLOCK rules\n  AND : MIN;\n  OR : MAX;\n  ACT : MIN;\n";
  const std::size_t rule_count = wide_rule_count();
  std::mt19937 rng(7);
  for (std::size_t r = 0; r < rule_count; ++r) {
    int sum = 0;
    f << "  RULE " << r + 1 << " : if ";
    for (int i = 0; i < 4; ++i) {
      const int t = static_cast<int>(rng() % 5);
      sum += t;
      f << (i ? " and " : "") << "x" << i << " is t" << t;
    }
    f << " then z is o" << (sum * 6 + 8) / 16 << ";\n";
  }
  f << "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
  return f.str();
}

// Singleton (zero-order Sugeno-like) output: 2 inputs x 7 Gaussians, the full 49-rule grid,
// 7 singleton consequents, weighted average (FCL COGS; fuzzylite WeightedAverage).
std::string singleton_system_fcl() {
  std::ostringstream f;
  f << "FUNCTION_BLOCK singleton\nVAR_INPUT\n  a : REAL;\n  b : REAL;\nEND_VAR\n"
    << "VAR_OUTPUT\n  z : REAL;\nEND_VAR\n";
  for (const char* v : {"a", "b"}) {
    f << "FUZZIFY " << v << "\n  RANGE := (-1 .. 1);\n";
    for (int t = 0; t < 7; ++t)
      f << "  TERM g" << t << " := Gaussian " << -1 + t / 3.0 << " 0.15;\n";
    f << "END_FUZZIFY\n";
  }
  f << "DEFUZZIFY z\n  RANGE := (-10 .. 10);\n";
  for (int t = 0; t < 7; ++t) f << "  TERM s" << t << " := " << -9 + 3 * t << ";\n";
  f << "  METHOD : COGS;\n  DEFAULT := 0;\nEND_DEFUZZIFY\n";
  f << "RULEBLOCK rules\n  AND : PROD;\n  OR : MAX;\n  ACT : MIN;\n";
  int n = 0;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j)
      f << "  RULE " << ++n << " : if a is g" << i << " and b is g" << j << " then z is s"
        << (i + j) / 2 << ";\n";
  f << "END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
  return f.str();
}

// Inputs spread over each variable's range (a little beyond it, to exercise clamping).
std::vector<std::vector<double>> fuzzy_inputs(
    const std::vector<std::pair<double, double>>& ranges) {
  std::mt19937 rng(42);
  std::vector<std::vector<double>> rows(kInputCount);
  for (auto& row : rows)
    for (auto [lo, hi] : ranges) row.push_back(std::uniform_real_distribution<double>(lo, hi)(rng));
  return rows;
}

class StiffisFuzzy : public Workload {
 public:
  enum class Centroid { kSampled, kExact };
  StiffisFuzzy(const std::string& fcl, Centroid centroid)
      : system_(std::make_unique<fuzzy::System>()) {
    fuzzy::Diagnostic error;
    if (!ruleformat::load_fcl(fcl, *system_, error))
      throw std::runtime_error("stiffis rejects the benchmark system: " +
                               std::string(error.message()));
    if (centroid == Centroid::kExact)
      for (std::size_t o = 0; o < system_->output_count; ++o)
        system_->outputs[o].defuzzifier = fuzzy::Defuzzifier::kCentroidExact;
    std::vector<std::pair<double, double>> ranges;
    for (std::size_t i = 0; i < system_->input_count; ++i)
      ranges.emplace_back(system_->inputs[i].range.min, system_->inputs[i].range.max);
    inputs_ = fuzzy_inputs(ranges);
    fuzzy::reset(*system_, workspace_);
  }
  double step(std::size_t i) override {
    const auto& in = inputs_[i % kInputCount];
    double out[fuzzy::kMaxOutputs];
    (void)fuzzy::evaluate(*system_, workspace_, std::span<const double>(in),
                          std::span<double>(out));
    return out[0];
  }

 private:
  std::unique_ptr<fuzzy::System> system_;
  fuzzy::Workspace workspace_;
  std::vector<std::vector<double>> inputs_;
};

class FuzzyliteFuzzy : public Workload {
 public:
  explicit FuzzyliteFuzzy(fl::Engine* engine) : engine_(engine) {
    std::string status;
    if (!engine_->isReady(&status)) throw std::runtime_error("fuzzylite not ready: " + status);
    for (auto* block : engine_->ruleBlocks())
      for (auto* rule : block->rules())
        if (!rule->isLoaded()) throw std::runtime_error("fuzzylite dropped: " + rule->getText());
    std::vector<std::pair<double, double>> ranges;
    for (auto* v : engine_->inputVariables()) ranges.emplace_back(v->getMinimum(), v->getMaximum());
    inputs_ = fuzzy_inputs(ranges);
  }
  double step(std::size_t i) override {
    const auto& in = inputs_[i % kInputCount];
    for (std::size_t v = 0; v < in.size(); ++v) engine_->getInputVariable(v)->setValue(in[v]);
    engine_->process();
    return engine_->getOutputVariable(0)->getValue();
  }

 private:
  std::unique_ptr<fl::Engine> engine_;
  std::vector<std::vector<double>> inputs_;
};

fl::Engine* fuzzylite_from_fcl(const std::string& fcl) {
  return fl::FclImporter().fromString(fcl);
}
fl::Engine* fuzzylite_shipped() {
  return fl::FisImporter().fromString(read_file(source_path("rules/ur5e_stability.fis")));
}
std::string shipped_fcl() {
  return read_file(source_path("rules/ur5e_stability.fcl"));
}

// ---- Kinematics -----------------------------------------------------------------------------

const kinematics::RobotModel& ur5e() {
  return *kinematics::find_ur_preset("ur5e");
}

// Which link compliance a kernel or cycle workload runs with.
enum class Links { kNone, kShipped, kAllSix };

// The shipped link model, rules/robots/ur5e_links.robot: links 2 and 3 compliant.
const kinematics::RobotModel& ur5e_links() {
  static const kinematics::RobotModel robot = [] {
    kinematics::RobotModel r;
    kinematics::RobotFileError error;
    if (!kinematics::parse_robot_file(read_file(source_path("rules/robots/ur5e_links.robot")), r,
                                      error))
      throw std::runtime_error("rules/robots/ur5e_links.robot refused");
    return r;
  }();
  return robot;
}

// The worst case: every link of the ur5e a beam with every rigidity finite.
const kinematics::RobotModel& ur5e_with_six_links() {
  static const kinematics::RobotModel robot = [] {
    kinematics::RobotModel r = ur5e();
    for (std::size_t i = 0; i < kinematics::kJointCount; ++i) {
      r.links[i].kind = kinematics::LinkComplianceKind::kBeam;
      r.links[i].beam = kinematics::BeamSection{std::hypot(r.joints[i].a_m, r.joints[i].d_m), 1e8,
                                                2.2e5, 2.9e5, 2.9e5};
    }
    return r;
  }();
  return robot;
}

const kinematics::RobotModel& ur5e_model(Links links) {
  switch (links) {
    case Links::kNone:
      break;
    case Links::kShipped:
      return ur5e_links();
    case Links::kAllSix:
      return ur5e_with_six_links();
  }
  return ur5e();
}

std::vector<kinematics::JointVector> postures() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  std::vector<kinematics::JointVector> q(kInputCount);
  for (auto& v : q)
    for (int j = 0; j < 6; ++j) v[j] = angle(rng);
  return q;
}

class StiffisKinematics : public Workload {
 public:
  explicit StiffisKinematics(bool with_jacobian) : with_jacobian_(with_jacobian), q_(postures()) {
    if (kinematics::prepare_chain(ur5e(), chain_).error != kinematics::ModelError::kNone)
      throw std::runtime_error("ur5e preset invalid");
  }
  double step(std::size_t i) override {
    const auto& q = q_[i % kInputCount];
    if (!with_jacobian_) return kinematics::forward_kinematics(chain_, q).translation_m.x();
    kinematics::pose_and_jacobian(chain_, q, frames_, jacobian_);
    return jacobian_(0, 0) + frames_.end.translation_m.x();
  }

 private:
  bool with_jacobian_;
  std::vector<kinematics::JointVector> q_;
  kinematics::Chain chain_;
  kinematics::JointFrames frames_;
  kinematics::Jacobian jacobian_;
};

KDL::Chain kdl_ur5e() {
  KDL::Chain chain;
  for (const auto& j : ur5e().joints)
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                                  KDL::Frame::DH(j.a_m, j.alpha_rad, j.d_m, j.theta_offset_rad)));
  return chain;
}

class KdlKinematics : public Workload {
 public:
  explicit KdlKinematics(bool with_jacobian) : with_jacobian_(with_jacobian), chain_(kdl_ur5e()) {
    fk_ = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain_);
    jac_solver_ = std::make_unique<KDL::ChainJntToJacSolver>(chain_);
    for (const auto& v : postures()) {
      KDL::JntArray q(6);
      for (unsigned j = 0; j < 6; ++j) q(j) = v[j];
      q_.push_back(q);
    }
  }
  double step(std::size_t i) override {
    const auto& q = q_[i % kInputCount];
    fk_->JntToCart(q, pose_);
    if (!with_jacobian_) return pose_.p.x();
    // KDL's Jacobian refers to the end frame origin, in base coordinates: the same J as ours.
    jac_solver_->JntToJac(q, jacobian_);
    return jacobian_(0, 0) + pose_.p.x();
  }

 private:
  bool with_jacobian_;
  KDL::Chain chain_;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk_;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac_solver_;
  std::vector<KDL::JntArray> q_;
  KDL::Frame pose_;
  KDL::Jacobian jacobian_{6};
};

// Inverse kinematics of the poses of postures(): stiffis all eight branches in closed form, KDL
// one solution by Levenberg-Marquardt (ChainIkSolverPos_LMA at its defaults) started 0.1 rad
// from the posture in every joint, as a tracking controller would start from the last one.
class StiffisInverseKinematics : public Workload {
 public:
  StiffisInverseKinematics() : q_(postures()) {
    if (kinematics::prepare_chain(ur5e(), chain_).error != kinematics::ModelError::kNone)
      throw std::runtime_error("ur5e preset invalid");
    for (const auto& q : q_) poses_.push_back(kinematics::forward_kinematics(chain_, q));
  }
  double step(std::size_t i) override {
    const std::size_t n = i % kInputCount;
    (void)kinematics::solve_ur_ik(chain_, poses_[n], q_[n], out_);
    return out_.solution[0].q_rad(0) + out_.count;
  }

 private:
  std::vector<kinematics::JointVector> q_;
  std::vector<kinematics::Pose> poses_;
  kinematics::Chain chain_;
  kinematics::IkSolutions out_;
};

class KdlInverseKinematics : public Workload {
 public:
  KdlInverseKinematics() : chain_(kdl_ur5e()) {
    KDL::ChainFkSolverPos_recursive fk(chain_);
    lma_ = std::make_unique<KDL::ChainIkSolverPos_LMA>(chain_);
    for (const auto& v : postures()) {
      KDL::JntArray q(6), seed(6);
      for (unsigned j = 0; j < 6; ++j) {
        q(j) = v[j];
        seed(j) = v[j] + 0.1;
      }
      KDL::Frame pose;
      fk.JntToCart(q, pose);
      goals_.push_back(pose);
      seeds_.push_back(seed);
    }
  }
  double step(std::size_t i) override {
    const std::size_t n = i % kInputCount;
    lma_->CartToJnt(seeds_[n], goals_[n], result_);
    return result_(0);
  }

 private:
  KDL::Chain chain_;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma_;
  std::vector<KDL::Frame> goals_;
  std::vector<KDL::JntArray> seeds_;
  KDL::JntArray result_{6};
};

class StiffnessKernel : public Workload {
 public:
  explicit StiffnessKernel(Links links = Links::kNone) : q_(postures()) {
    if (stiffness::prepare_model(ur5e_model(links), stiffness::Settings{}, model_).robot.error !=
        kinematics::ModelError::kNone)
      throw std::runtime_error("ur5e model invalid");
  }
  double step(std::size_t i) override {
    (void)stiffness::compute(model_, workspace_, q_[i % kInputCount], out_);
    return out_.working_stiffness_n_per_mm;
  }

 private:
  std::vector<kinematics::JointVector> q_;
  stiffness::Model model_;
  stiffness::Workspace workspace_;
  stiffness::Output out_;
};

// ---- Planner ----------------------------------------------------------------------------

// The ur5e with a polishing head 100 mm off the flange axis and 150 mm out (the README's plan):
// a rotation about the tool axis then really moves the arm.
kinematics::RobotModel ur5e_head_robot() {
  kinematics::RobotModel robot = ur5e();
  robot.has_tool = true;
  robot.tool.translation_m = kinematics::Vector3(0, 0.1, 0.15);
  return robot;
}

stiffness::Model ur5e_with_head() {
  stiffness::Model model;
  if (stiffness::prepare_model(ur5e_head_robot(), stiffness::Settings{}, model).robot.error !=
      kinematics::ModelError::kNone)
    throw std::runtime_error("ur5e preset invalid");
  return model;
}

// The in-loop search at the firmware's default: 36 rotations, each an IK and a kernel call.
class ToolAxisSearch : public Workload {
 public:
  ToolAxisSearch() : q_(postures()), model_(ur5e_with_head()) {}
  double step(std::size_t i) override {
    (void)planner::search_tool_axis(model_, workspace_, q_[i % kInputCount], settings_, advice_);
    return advice_.rotation_rad;
  }

 private:
  std::vector<kinematics::JointVector> q_;
  stiffness::Model model_;
  stiffness::Workspace workspace_;
  planner::ToolAxisSearchSettings settings_{};
  planner::ToolAxisAdvice advice_;
};

// One point of the path programme: the transitions from one point's 8 x 36 candidates to the
// next one's (both passes of max-min), on candidates evaluated at two raster points 10 mm apart.
class PathDpPoint : public Workload {
 public:
  static constexpr std::uint16_t kSamples = 36;
  PathDpPoint()
      : cells_(2 * planner::kPathBranches * kSamples),
        predecessor_(planner::path_predecessor_cells(2, kSamples)),
        values_(planner::path_value_cells(kSamples)),
        chosen_(2) {
    const stiffness::Model model = ur5e_with_head();
    stiffness::Workspace ws;
    kinematics::JointVector q;
    q << 0.3, -1.2, 1.5, -1.9, -1.6, 0.4;
    kinematics::Pose pose = kinematics::forward_kinematics(model.chain, q);
    std::vector<double> rotations(kSamples);
    for (std::size_t s = 0; s < kSamples; ++s)
      rotations[s] = -3.14159 + 0.17453 * static_cast<double>(s);
    const std::span<planner::PathCandidate> all(cells_);
    const std::size_t row = planner::kPathBranches * kSamples;
    bool ok = planner::evaluate_path_point(model, ws, pose, rotations, {}, {}, q, all.first(row)) ==
              planner::PathStatus::kOk;
    pose.translation_m.x() += 0.01;
    ok = ok && planner::evaluate_path_point(model, ws, pose, rotations, {}, all.first(row), q,
                                            all.subspan(row)) == planner::PathStatus::kOk;
    if (!ok) throw std::runtime_error("path DP workload: candidates not evaluated");
  }
  double step(std::size_t) override {
    (void)planner::plan_path(cells_, 2, kSamples, settings_, predecessor_, values_, chosen_,
                             result_);
    return result_.objective_min;
  }

 private:
  std::vector<planner::PathCandidate> cells_;
  std::vector<std::uint16_t> predecessor_;
  std::vector<double> values_;
  std::vector<std::uint16_t> chosen_;
  planner::PathPlanSettings settings_{};
  planner::PathPlanResult result_;
};

// The whole control cycle as the firmware runs it on one sample: decode and assemble the three
// JOINTS frames, kernel, engine, encode RESULT, INDICES and STATUS (sockets excluded).
// With a reload, every sample comes right after a hot reload (two rule sets taken in turn): the
// firmware's way (rules prepared on the reloader's thread, adoption a pointer swap) or the
// former one (the cycle resets the engine for rules it has not seen) for comparison.
// With ADVICE, every sample also gets the tool-axis search the firmware runs when
// advice.enabled (the shipped 36 rotations over 360 deg) and its ADVICE frame.
enum class Reload { kNone, kPreparedOffTheCycle, kResetInTheCycle };
enum class Advice { kOff, kEverySample };

class WholeCycle : public Workload {
 public:
  explicit WholeCycle(Reload reload = Reload::kNone, Advice advice = Advice::kOff,
                      Links links = Links::kNone)
      : reload_(reload), rules_(std::make_unique<cycle::PreparedRules[]>(2)) {
    advice_.enabled = advice == Advice::kEverySample;
    cycle::Settings settings;
    // ADVICE on the arm with the head, as the search row: at the bare flange every rotation is
    // the same posture (the cost is the same, the answers trivial).
    settings.robot = advice == Advice::kEverySample ? ur5e_head_robot() : ur5e_model(links);
    if (cycle::prepare(settings, model_) != cycle::SetupError::kNone)
      throw std::runtime_error("cycle set-up refused");
    fuzzy::Diagnostic error;
    cycle::RuleSet& rules = rules_[0].rules;
    if (!ruleformat::load_fcl(shipped_fcl(), rules.system, error))
      throw std::runtime_error("shipped rules refused: " + std::string(error.message()));
    const cycle::Binding bindings[] = {{"stiffness", cycle::Quantity::kWorkingStiffness},
                                       {"deformation", cycle::Quantity::kDeformation},
                                       {"damping", cycle::Quantity::kDamping}};
    cycle::BindReport report;
    if (!cycle::bind_rules(bindings, "stability", rules, report))
      throw std::runtime_error("shipped rules do not bind");
    rules_[1].rules = rules;
    rules_[1].rules.generation = rules.generation + 1;
    for (std::size_t k = 0; k < 2; ++k) cycle::prepare_rules(rules_[k]);
    const auto q = postures();
    for (std::size_t i = 0; i < kInputCount; ++i) {
      for (std::size_t pair = 0; pair < 3; ++pair) {
        canproto::JointsMessage m;
        m.pair = static_cast<canproto::JointPair>(pair);
        m.q_rad = {q[i][static_cast<Eigen::Index>(2 * pair)],
                   q[i][static_cast<Eigen::Index>(2 * pair + 1)]};
        m.sequence = static_cast<std::uint8_t>(i);
        (void)canproto::encode(m, protocol_, frames_[i][pair]);
      }
    }
    // Every sample must be answered (and advised), or the benchmark would time an early exit.
    for (std::size_t i = 0; i < kInputCount; ++i)
      if (step(i) < 0)
        throw std::runtime_error("whole cycle did not publish (or advise) sample " +
                                 std::to_string(i));
    assembler_.reset();
  }
  double step(std::size_t i) override {
    node::JointSample sample;
    bool ready = false;
    for (const canproto::Frame& f : frames_[i % kInputCount]) {
      now_ns_ += 10'000;
      ready = assembler_.push(f, now_ns_, sample).status == node::AssembleStatus::kSampleReady;
    }
    now_ns_ += 2'000'000;
    if (!ready) return -1;
    cycle::Result result;
    cycle::PreparedRules& rules = rules_[reload_ == Reload::kNone ? 0 : i % 2];
    node::ResultFrames out;
    std::uint8_t encode_flags = 0;
    const cycle::CycleStatus cycle_status =
        reload_ == Reload::kPreparedOffTheCycle
            ? node::answer_sample(model_, rules, workspace_, sample, assembler_.force_n(),
                                  assembler_.damping_ratio(), protocol_, result, out, encode_flags)
            : node::answer_sample(model_, rules.rules, workspace_, sample, assembler_.force_n(),
                                  assembler_.damping_ratio(), protocol_, result, out, encode_flags);
    if (cycle_status != cycle::CycleStatus::kPublished) return -2;
    const canproto::StatusMessage status = node::status_for(result, sample.sequence);
    (void)canproto::encode(status, protocol_, status_frame_);
    // A search that tried every rotation and found none feasible costs what a successful one
    // does; any other refusal would be an early exit.
    if (advice_.enabled &&
        node::advise_sample(advice_, workspace_, sample, protocol_, advice_ws_, advice_frame_) !=
            node::AdviceStatus::kReady &&
        advice_ws_.last_search != planner::SearchStatus::kNoFeasibleSample) {
      return -3;
    }
    return result.stability + out.result.data[0] + status_frame_.data[7] + advice_frame_.data[7];
  }

 private:
  Reload reload_;
  cycle::Model model_;
  std::unique_ptr<cycle::PreparedRules[]> rules_;
  cycle::Workspace workspace_;
  canproto::ProtocolConfig protocol_;
  node::SampleAssembler assembler_;
  std::vector<std::array<canproto::Frame, 3>> frames_ =
      std::vector<std::array<canproto::Frame, 3>>(kInputCount);
  canproto::Frame status_frame_;
  node::AdviceSetup advice_;
  node::AdviceWorkspace advice_ws_;
  canproto::Frame advice_frame_;
  std::int64_t now_ns_ = 0;
};

template <class T, auto... Args>
std::unique_ptr<Workload> make() {
  return std::make_unique<T>(Args...);
}

}  // namespace

const std::vector<WorkloadInfo>& workloads() {
  using C = StiffisFuzzy::Centroid;
  static const std::vector<WorkloadInfo> all = [] {
    std::vector<WorkloadInfo> w;
    const char* shipped = "fuzzy: shipped system, centroid (stiffis 101 points, fuzzylite 100)";
    w.push_back({shipped, "stiffis", "fuzzy_shipped/stiffis", [] {
                   return std::unique_ptr<Workload>(new StiffisFuzzy(shipped_fcl(), C::kSampled));
                 }});
    w.push_back({shipped, "fuzzylite", "fuzzy_shipped/fuzzylite", [] {
                   return std::unique_ptr<Workload>(new FuzzyliteFuzzy(fuzzylite_shipped()));
                 }});
    const char* exact = "fuzzy: shipped system, exact centroid (fuzzylite: 100 points)";
    w.push_back({exact, "stiffis", "fuzzy_shipped_exact/stiffis", [] {
                   return std::unique_ptr<Workload>(new StiffisFuzzy(shipped_fcl(), C::kExact));
                 }});
    w.push_back({exact, "fuzzylite", "fuzzy_shipped_exact/fuzzylite", [] {
                   return std::unique_ptr<Workload>(new FuzzyliteFuzzy(fuzzylite_shipped()));
                 }});
    static const std::string wide = "fuzzy: 4 inputs x 5 terms, " +
                                    std::to_string(wide_rule_count()) +
                                    " rules, 7 output terms, centroid";
    w.push_back({wide, "stiffis", "fuzzy_wide/stiffis", [] {
                   return std::unique_ptr<Workload>(
                       new StiffisFuzzy(wide_system_fcl(), C::kSampled));
                 }});
    w.push_back({wide, "fuzzylite", "fuzzy_wide/fuzzylite", [] {
                   return std::unique_ptr<Workload>(
                       new FuzzyliteFuzzy(fuzzylite_from_fcl(wide_system_fcl())));
                 }});
    const char* singleton = "fuzzy: 2 inputs x 7 Gaussians, 49 rules, singleton weighted average";
    w.push_back({singleton, "stiffis", "fuzzy_singleton/stiffis", [] {
                   return std::unique_ptr<Workload>(
                       new StiffisFuzzy(singleton_system_fcl(), C::kSampled));
                 }});
    w.push_back({singleton, "fuzzylite", "fuzzy_singleton/fuzzylite", [] {
                   return std::unique_ptr<Workload>(
                       new FuzzyliteFuzzy(fuzzylite_from_fcl(singleton_system_fcl())));
                 }});
    const char* fk = "kinematics: UR5e forward kinematics";
    w.push_back({fk, "stiffis", "fk/stiffis", make<StiffisKinematics, false>});
    w.push_back({fk, "KDL", "fk/kdl", make<KdlKinematics, false>});
    const char* fkj = "kinematics: UR5e forward kinematics + Jacobian";
    w.push_back({fkj, "stiffis", "fk_jacobian/stiffis", make<StiffisKinematics, true>});
    w.push_back({fkj, "KDL", "fk_jacobian/kdl", make<KdlKinematics, true>});
    const char* ik =
        "kinematics: UR5e inverse kinematics (stiffis: all 8 solutions, closed form; "
        "KDL: 1 solution, LMA from 0.1 rad away)";
    w.push_back({ik, "stiffis", "ur_ik/stiffis", make<StiffisInverseKinematics>});
    w.push_back({ik, "KDL", "ur_ik/kdl", make<KdlInverseKinematics>});
    w.push_back({"stiffness kernel: FK, J, compliance, deflection, all indices", "stiffis",
                 "kernel/stiffis", make<StiffnessKernel>});
    w.push_back({"stiffness kernel, link compliance on links 2 and 3 (ur5e_links.robot)", "stiffis",
                 "kernel_links/stiffis", make<StiffnessKernel, Links::kShipped>});
    w.push_back({"stiffness kernel, link compliance on all six links", "stiffis",
                 "kernel_links6/stiffis", make<StiffnessKernel, Links::kAllSix>});
    w.push_back(
        {"whole cycle: decode 3 JOINTS frames, kernel, engine, encode RESULT/INDICES/STATUS",
         "stiffis", "cycle/stiffis", make<WholeCycle>});
    w.push_back({"whole cycle, link compliance on links 2 and 3 (ur5e_links.robot)", "stiffis",
                 "cycle_links/stiffis",
                 make<WholeCycle, Reload::kNone, Advice::kOff, Links::kShipped>});
    w.push_back({"whole cycle, link compliance on all six links", "stiffis", "cycle_links6/stiffis",
                 make<WholeCycle, Reload::kNone, Advice::kOff, Links::kAllSix>});
    const char* reload = "whole cycle, every sample right after a hot reload (two rule sets)";
    w.push_back({reload, "stiffis", "cycle_reload/stiffis",
                 make<WholeCycle, Reload::kPreparedOffTheCycle>});
    w.push_back({reload, "reset in the cycle", "cycle_reload/reset_in_cycle",
                 make<WholeCycle, Reload::kResetInTheCycle>});
    w.push_back({"planner: in-loop tool-axis search, 36 rotations (IK + kernel each)", "stiffis",
                 "tool_axis_search/stiffis", make<ToolAxisSearch>});
    w.push_back({"planner: path DP, one point (8 branches x 36 rotations, max-min)", "stiffis",
                 "path_dp_point/stiffis", make<PathDpPoint>});
    w.push_back(
        {"whole cycle + ADVICE on every sample (UR5e with the head): the tool-axis search at N = "
         "36 over 360 deg, encode ADVICE",
         "stiffis", "cycle_advice/stiffis", make<WholeCycle, Reload::kNone, Advice::kEverySample>});
    return w;
  }();
  return all;
}

std::vector<Footprint> footprints() {
  return {
      {"fuzzy::System (capacity-sized)", sizeof(fuzzy::System)},
      {"fuzzy::Workspace", sizeof(fuzzy::Workspace)},
      {"stiffness::Model", sizeof(stiffness::Model)},
      {"stiffness::Workspace", sizeof(stiffness::Workspace)},
      {"stiffness::Output", sizeof(stiffness::Output)},
      {"cycle::Workspace (kernel + engine workspaces)", sizeof(cycle::Workspace)},
      {"node::SampleAssembler", sizeof(node::SampleAssembler)},
      {"node::AdviceWorkspace", sizeof(node::AdviceWorkspace)},
  };
}

}  // namespace stiffis::bench
