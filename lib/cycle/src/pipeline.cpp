#include <stiffis/cycle/pipeline.h>

#include <cmath>

#include <stiffis/fuzzy/membership.h>

namespace stiffis::cycle {
namespace {

bool finite3(const std::array<Scalar, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

// The kernel model for `force_n`: the model's default wrench with its force part replaced.
// Re-prepared only when the force changed (a LOAD frame with a new value), so the common cycle
// pays nothing for it.
bool load_kernel(const Model& model, Workspace& ws, const std::array<Scalar, 3>& force_n) {
  if (ws.loaded_for == &model && ws.loaded_force_n == force_n) return true;
  stiffness::Settings settings = model.settings.kernel;
  settings.working_wrench.head<3>() = kinematics::Vector3(force_n[0], force_n[1], force_n[2]);
  stiffness::Model prepared;
  const stiffness::ModelStatus status =
      stiffness::prepare_model(model.settings.robot, settings, prepared);
  if (status.robot.error != kinematics::ModelError::kNone || !status.settings_valid) {
    return false;
  }
  ws.loaded_kernel = prepared;
  ws.loaded_force_n = force_n;
  if (ws.loaded_for == &model) ++ws.counters.load_changes;
  ws.loaded_for = &model;
  return true;
}

void clear_values(Result& out) {
  out.working_stiffness_n_per_mm = 0;
  out.deformation_um = 0;
  out.stability = 0;
  out.normal_stiffness_n_per_mm = 0;
  out.min_stiffness_n_per_mm = 0;
  out.condition_number = 0;
  out.fuzzy_inputs = {};
}

}  // namespace

SetupError prepare(const Settings& settings, Model& model) {
  if (!std::isfinite(settings.default_damping_ratio) || settings.default_damping_ratio < 0) {
    return SetupError::kDampingInvalid;
  }
  stiffness::Model kernel;
  const stiffness::ModelStatus status =
      stiffness::prepare_model(settings.robot, settings.kernel, kernel);
  if (status.robot.error != kinematics::ModelError::kNone) {
    model.robot_check = status.robot;
    return SetupError::kRobotInvalid;
  }
  if (!status.settings_valid) {
    model.settings_error = status.settings_error;
    return SetupError::kSettingsInvalid;
  }
  model.settings = settings;
  model.kernel = kernel;
  model.robot_check = {};
  model.settings_error = stiffness::SettingsError::kNone;
  return SetupError::kNone;
}

const char* to_string(SetupError error) {
  switch (error) {
    case SetupError::kNone:
      return "ok";
    case SetupError::kRobotInvalid:
      return "invalid robot model";
    case SetupError::kSettingsInvalid:
      return "invalid kernel settings (NaN/inf value, zero normal, negative threshold, |force| "
             "not 0 or within [1e-6, 1e6] N, or |moment| above 1e6 N m)";
    case SetupError::kDampingInvalid:
      return "invalid default damping ratio (NaN/inf or negative)";
  }
  return "unknown setup error";
}

const char* to_string(CycleStatus status) {
  switch (status) {
    case CycleStatus::kPublished:
      return "published";
    case CycleStatus::kJointsRejected:
      return "joint angles rejected by the kernel";
    case CycleStatus::kLoadRejected:
      return "latched load or damping not usable";
    case CycleStatus::kEngineFault:
      return "fuzzy engine refused its inputs";
  }
  return "unknown cycle status";
}

Scalar quantity_value(Quantity q, const stiffness::Output& kernel, Scalar damping_ratio) {
  switch (q) {
    case Quantity::kWorkingStiffness:
      return kernel.working_stiffness_n_per_mm;
    case Quantity::kDeformation:
      return kernel.deflection_mm;
    case Quantity::kDamping:
      return damping_ratio;
    case Quantity::kDirectionalStiffness:
      return kernel.force_direction_stiffness_n_per_mm;
    case Quantity::kNormalStiffness:
      return kernel.normal_stiffness_n_per_mm;
    case Quantity::kMinStiffness:
      return kernel.min_stiffness_n_per_mm;
    case Quantity::kMaxStiffness:
      return kernel.max_stiffness_n_per_mm;
    case Quantity::kConditionNumber:
      return kernel.condition_number;
    case Quantity::kManipulability:
      return kernel.manipulability;
  }
  return 0;
}

StabilityClass stability_class(const RuleSet& rules, Scalar value) {
  const int term = fuzzy::dominant_term(rules.system.outputs[rules.stability_output], rules.system,
                                        static_cast<fuzzy::Scalar>(value));
  if (term < 0) return StabilityClass::kLess;
  return rules.term_class[static_cast<std::size_t>(term)];
}

namespace {

void begin_result(Workspace& ws, Result& out) {
  ++ws.counters.samples;
  out.inputs_clamped = false;
  out.stability_class = StabilityClass::kLess;
  out.kernel_status = stiffness::Status::kOk;
  out.engine_status = fuzzy::EvalStatus::kOk;
  clear_values(out);
}

// True when `rules` differ from the RuleSet of the previous call (counted as a rule change).
bool note_rules(const RuleSet& rules, Workspace& ws) {
  if (ws.rules == &rules && ws.rules_generation == rules.generation) return false;
  if (ws.rules != nullptr) ++ws.counters.rule_changes;
  ws.rules = &rules;
  ws.rules_generation = rules.generation;
  return true;
}

// The cycle after the engine memory `engine` has been prepared for `rules.system`.
CycleStatus process_with(const Model& model, const RuleSet& rules, fuzzy::Workspace& engine,
                         Workspace& ws, const kinematics::JointVector& q_rad,
                         const std::array<Scalar, 3>& force_n, Scalar damping_ratio, Result& out) {
  if (!finite3(force_n) || !std::isfinite(damping_ratio) || !load_kernel(model, ws, force_n)) {
    ++ws.counters.load_rejected;
    out.state = State::kFault;
    return CycleStatus::kLoadRejected;
  }

  const stiffness::Status kernel_status =
      stiffness::compute(ws.loaded_kernel, ws.kernel, q_rad, ws.kernel_output);
  out.kernel_status = kernel_status;
  if (kernel_status == stiffness::Status::kRejectedNotFinite ||
      kernel_status == stiffness::Status::kRejectedOutOfLimits) {
    ++ws.counters.joints_rejected;
    out.state = State::kFault;
    return CycleStatus::kJointsRejected;
  }
  const stiffness::Output& k = ws.kernel_output;

  const std::size_t input_count = rules.system.input_count;
  for (std::size_t i = 0; i < input_count; ++i) {
    out.fuzzy_inputs[i] =
        static_cast<fuzzy::Scalar>(quantity_value(rules.input_quantity[i], k, damping_ratio));
  }
  std::array<fuzzy::Scalar, fuzzy::kMaxOutputs> outputs{};
  const fuzzy::EvalStatus engine_status = fuzzy::evaluate(
      rules.system, engine, std::span<const fuzzy::Scalar>(out.fuzzy_inputs.data(), input_count),
      std::span<fuzzy::Scalar>(outputs.data(), rules.system.output_count));
  out.engine_status = engine_status;
  if (engine_status != fuzzy::EvalStatus::kOk) {
    ++ws.counters.engine_faults;
    out.state = State::kFault;
    return CycleStatus::kEngineFault;
  }

  out.working_stiffness_n_per_mm = k.working_stiffness_n_per_mm;
  out.deformation_um = k.deflection_mm * 1000;
  out.stability = static_cast<Scalar>(outputs[rules.stability_output]);
  out.normal_stiffness_n_per_mm = k.normal_stiffness_n_per_mm;
  out.min_stiffness_n_per_mm = k.min_stiffness_n_per_mm;
  out.condition_number = k.condition_number;
  out.stability_class = stability_class(rules, out.stability);

  bool clamped = false;
  for (std::size_t i = 0; i < input_count; ++i) {
    clamped = clamped || (engine.report().input_flags[i] & fuzzy::kInputClamped) != 0;
  }
  if (clamped) {
    out.inputs_clamped = true;
    ++ws.counters.inputs_clamped;
  }

  // Precedence when several hold: singular posture says more than "no rule fired". A fired rule
  // whose set has no area at the samples also yields the default, which is what kNoRuleFired
  // means ("default output sent").
  const bool no_rule_fired = (engine.report().output_flags[rules.stability_output] &
                              (fuzzy::kOutputNoRuleFired | fuzzy::kOutputZeroArea)) != 0;
  if (kernel_status == stiffness::Status::kNearSingular) {
    out.state = State::kSingular;
    ++ws.counters.singular;
  } else if (no_rule_fired) {
    out.state = State::kNoRuleFired;
  } else {
    out.state = State::kOk;
  }
  if (no_rule_fired) ++ws.counters.no_rule_fired;
  ++ws.counters.published;
  return CycleStatus::kPublished;
}

}  // namespace

CycleStatus process(const Model& model, const RuleSet& rules, Workspace& ws,
                    const kinematics::JointVector& q_rad, const std::array<Scalar, 3>& force_n,
                    Scalar damping_ratio, Result& out) {
  begin_result(ws, out);
  if (note_rules(rules, ws)) fuzzy::reset(rules.system, ws.fuzzy);
  return process_with(model, rules, ws.fuzzy, ws, q_rad, force_n, damping_ratio, out);
}

void prepare_rules(PreparedRules& p) {
  fuzzy::reset(p.rules.system, p.fuzzy);
}

CycleStatus process(const Model& model, PreparedRules& rules, Workspace& ws,
                    const kinematics::JointVector& q_rad, const std::array<Scalar, 3>& force_n,
                    Scalar damping_ratio, Result& out) {
  begin_result(ws, out);
  (void)note_rules(rules.rules, ws);
  if (!fuzzy::is_reset_for(rules.fuzzy, rules.rules.system)) {
    ++ws.counters.engine_faults;
    out.state = State::kFault;
    return CycleStatus::kEngineFault;
  }
  return process_with(model, rules.rules, rules.fuzzy, ws, q_rad, force_n, damping_ratio, out);
}

}  // namespace stiffis::cycle
