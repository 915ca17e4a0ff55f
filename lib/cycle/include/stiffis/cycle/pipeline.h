#pragma once
// The control cycle for one joint sample: stiffness kernel -> fuzzy engine -> the numbers an
// answer carries, in engineering units. It knows no wire format: stiffis::node maps a Result to
// protocol messages, and the host simulator runs the same node code to know the answer it must
// receive.
//
//   cycle::Model model;                                  // once, at start-up
//   if (cycle::prepare(settings, model) != cycle::SetupError::kNone) ...refuse to start...
//   cycle::Workspace ws;                                 // once per thread
//   ...per complete joint sample:
//   cycle::Result result;
//   if (cycle::process(model, rules, ws, q_rad, force_n, damping_ratio, result) ==
//       cycle::CycleStatus::kPublished) ...publish result...
//
// Model (read-only: robot, default load, normal, thresholds) vs Workspace (per-instance: the
// kernel and fuzzy workspaces, the kernel model for the latched load, counters). The RuleSet is
// passed per call so that a hot reload swaps it between two calls; the Workspace notices a new
// RuleSet (address or generation) and resets its fuzzy state.
//
// Units: joint angles rad, force N (base frame), damping ratio 1, results as named per field.
// Cost of process(): one kernel compute (+ one kernel re-preparation when the latched force
// changed), one fuzzy evaluation (O(rules x inputs + output samples)), one pass over the
// stability output's terms. Memory: no heap; Model, Workspace and Result are caller-owned
// fixed-size values (Workspace holds the fuzzy workspace: keep it static or on the caller's
// heap, not on a small stack). Errors: none thrown; a refused input is a CycleStatus, with the
// Result written (state kFault). No OS calls. Re-entrancy: Model and RuleSet are read-only and
// may be shared; one Workspace per thread.

#include <array>
#include <cstdint>

#include <stiffis/cycle/rule_set.h>
#include <stiffis/cycle/stability_class.h>
#include <stiffis/fuzzy/engine.h>
#include <stiffis/kinematics/robot_model.h>
#include <stiffis/kinematics/types.h>
#include <stiffis/stiffness/kernel.h>

namespace stiffis::cycle {

/// Everything the pipeline is set up with (from the firmware config).
struct Settings {
  kinematics::RobotModel robot{};  ///< the arm, joint stiffness included
  /// Kernel options; working_wrench is the default load (used until a LOAD frame arrives, and
  /// the shape of the wrench for later ones: LOAD replaces its force part).
  stiffness::Settings kernel{};
  Scalar default_damping_ratio = Scalar(0.05);  ///< damping until a PROCESS frame arrives
};

/// Why prepare() refused.
enum class SetupError : std::uint8_t {
  kNone,
  kRobotInvalid,     ///< kinematics::validate_robot_model() failed (see Model::robot_check)
  kSettingsInvalid,  ///< a kernel setting refused by prepare_model (see Model::settings_error)
  kDampingInvalid,   ///< default damping ratio NaN/inf or negative
};

/// The read-only model of one pipeline.
struct Model {
  Settings settings{};                   ///< as given to prepare()
  stiffness::Model kernel{};             ///< prepared with the default load
  kinematics::ModelCheck robot_check{};  ///< details when prepare() said kRobotInvalid
  /// Details when prepare() said kSettingsInvalid (stiffness::to_string names the bound).
  stiffness::SettingsError settings_error = stiffness::SettingsError::kNone;
};

/// Validate `settings` and fill `model` (untouched on error).
[[nodiscard]] SetupError prepare(const Settings& settings, Model& model);

/// Static English text of a SetupError.
[[nodiscard]] const char* to_string(SetupError error);

/// What process() produced.
enum class CycleStatus : std::uint8_t {
  kPublished,       ///< Result complete: publish it (state says ok/singular/no rule fired)
  kJointsRejected,  ///< the kernel refused the angles (robot limits, not finite): nothing to
                    ///< publish, Result::state = kFault
  kLoadRejected,    ///< the latched force or damping is not finite: nothing to publish, kFault
  kEngineFault,     ///< the fuzzy engine refused its inputs: nothing to publish, kFault
};

/// Static English text of a CycleStatus.
[[nodiscard]] const char* to_string(CycleStatus status);

/// How an answer is to be read. A node maps it to its wire's state (stiffis::node::to_wire).
enum class State : std::uint8_t {
  kOk,           ///< computed from a regular posture, at least one rule fired
  kSingular,     ///< the posture is near-singular: values finite but not meaningful
  kNoRuleFired,  ///< no rule fired (or the fired sets have no area): the output's DEFAULT
  kFault,        ///< nothing to publish (see CycleStatus)
};

/// The answer to one joint sample, in engineering units (not quantized).
struct Result {
  State state = State::kOk;  ///< ok / singular / no rule fired / fault
  StabilityClass stability_class = StabilityClass::kLess;  ///< class of the stability value
  bool inputs_clamped = false;  ///< at least one fuzzy input lay outside its range (clamped)
  Scalar working_stiffness_n_per_mm = 0;  ///< |F| / |dp|, N/mm
  Scalar deformation_um = 0;              ///< |dp|, micrometres
  Scalar stability = 0;                   ///< the stability output's crisp value
  Scalar normal_stiffness_n_per_mm = 0;   ///< k_n along the surface normal, N/mm
  Scalar min_stiffness_n_per_mm = 0;      ///< smallest translational stiffness, N/mm
  Scalar condition_number = 0;            ///< Frobenius condition number of C_t, 1
  std::array<fuzzy::Scalar, fuzzy::kMaxInputs> fuzzy_inputs{};  ///< what the engine received
  stiffness::Status kernel_status = stiffness::Status::kOk;     ///< the kernel's verdict
  fuzzy::EvalStatus engine_status = fuzzy::EvalStatus::kOk;     ///< the engine's verdict
};

/// Per-cause counters of one Workspace (uint32, wrap after 2^32).
struct Counters {
  std::uint32_t samples = 0;          ///< process() calls
  std::uint32_t published = 0;        ///< kPublished
  std::uint32_t singular = 0;         ///< published with state kSingular
  std::uint32_t no_rule_fired = 0;    ///< published with state kNoRuleFired
  std::uint32_t inputs_clamped = 0;   ///< published with at least one fuzzy input clamped
  std::uint32_t joints_rejected = 0;  ///< kJointsRejected
  std::uint32_t load_rejected = 0;    ///< kLoadRejected
  std::uint32_t engine_faults = 0;    ///< kEngineFault
  std::uint32_t load_changes = 0;     ///< kernel re-prepared for a new latched force
  std::uint32_t rule_changes = 0;     ///< a new RuleSet was adopted (fuzzy state reset)
};

/// Per-instance working memory (the "Data"). Construct once; reusable for any Model.
struct Workspace {
  stiffness::Model loaded_kernel{};        ///< kernel model for the force last seen
  std::array<Scalar, 3> loaded_force_n{};  ///< that force (N, base frame)
  const Model* loaded_for = nullptr;       ///< model loaded_kernel was derived from
  stiffness::Workspace kernel{};           ///< kernel counters and frames
  stiffness::Output kernel_output{};       ///< the last accepted posture's full kernel output
  fuzzy::Workspace fuzzy{};                ///< engine memory for a plain RuleSet (not Prepared)
  const RuleSet* rules = nullptr;          ///< RuleSet the fuzzy workspace was reset for
  std::uint32_t rules_generation = 0;      ///< its generation
  Counters counters{};                     ///< per-cause counters
};

/// Answer one joint vector `q_rad` (rad) with the latched force (N, base frame) and damping ratio.
/// `out` is fully written for every status (state kFault when nothing is to be published).
/// A RuleSet not seen before (address or generation) first costs a fuzzy::reset() of
/// ws.fuzzy inside this call; a real-time cycle that hot-reloads uses PreparedRules instead.
[[nodiscard]] CycleStatus process(const Model& model, const RuleSet& rules, Workspace& ws,
                                  const kinematics::JointVector& q_rad,
                                  const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
                                  Result& out);

/// A RuleSet with the fuzzy engine already prepared for it: what a hot reload hands to a
/// real-time cycle, so that adopting new rules is a pointer swap. prepare_rules() does the
/// expensive part (fuzzy::reset: output-term sampling and exact-centroid tables) on the
/// reloader's thread; once adopted, `fuzzy` is the cycle's engine memory (one thread at a time).
struct PreparedRules {
  RuleSet rules{};           ///< the rules (read-only while in use)
  fuzzy::Workspace fuzzy{};  ///< prepared for rules.system by prepare_rules()
};

/// Prepare `p.fuzzy` for `p.rules.system`; call after every change of p.rules (and after a copy:
/// the preparation refers to the System by address). Cost as fuzzy::reset(); no heap.
void prepare_rules(PreparedRules& p);

/// process() with rules prepared off the cycle: never prepares the engine, whatever changed. A
/// `rules.fuzzy` not prepared for `rules.rules.system` is refused as kEngineFault (counted).
[[nodiscard]] CycleStatus process(const Model& model, PreparedRules& rules, Workspace& ws,
                                  const kinematics::JointVector& q_rad,
                                  const std::array<Scalar, 3>& force_n, Scalar damping_ratio,
                                  Result& out);

/// The kernel quantity `q` of the last kernel output (units as documented in Quantity).
[[nodiscard]] Scalar quantity_value(Quantity q, const stiffness::Output& kernel,
                                    Scalar damping_ratio);

/// Stability class of a crisp `value` of output `rules.stability_output`: the class of the term
/// of greatest membership at `value` (the first such term on ties).
[[nodiscard]] StabilityClass stability_class(const RuleSet& rules, Scalar value);

}  // namespace stiffis::cycle
