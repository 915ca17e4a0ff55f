#pragma once
// What the planner maximises at one posture: a number computed from the stiffness kernel's
// Output (N/mm for the stiffness objectives, the rule file's output units for kStability).
//
// kStability needs a fuzzy engine. The core's engines (the firmware's pipeline, the CLI's rule
// file) each own one with its own memory and bindings, so the caller hands the evaluation in as a
// function pointer and a context (StabilityEvaluator): no heap, no virtual calls, no copy of an
// engine here.
//
// Cost: O(1) for the stiffness objectives; the evaluator's cost for kStability. Memory: no heap.
// Re-entrancy: objective_value() is pure except for what the evaluator does to its context.
// Errors: an ObjectiveStatus.

#include <stiffis/stiffness/kernel.h>

#include <cstdint>

namespace stiffis::planner {

/// What is maximised.
enum class Objective : std::uint8_t {
  kWorkingStiffness,           ///< |F| / |dp| under the model's working wrench, N/mm
  kNormalStiffness,            ///< 1 / (n^T C_t n) along the model's surface normal, N/mm
  kMinTranslationalStiffness,  ///< 1 / largest eigenvalue of C_t (softest direction), N/mm
  kStability,                  ///< the rule file's stability output, via a StabilityEvaluator
};

/// A caller's fuzzy evaluation of one kernel output, for Objective::kStability.
struct StabilityEvaluator {
  /// Writes the stability of `kernel` to `stability`; false when the engine refused (the
  /// candidate is then not feasible). Called once per evaluated posture, on the caller's thread.
  bool (*evaluate)(void* context, const stiffness::Output& kernel,
                   kinematics::Scalar& stability) = nullptr;
  void* context = nullptr;  ///< passed to `evaluate` unchanged (the engine, its workspace)
};

/// Outcome of objective_value().
enum class ObjectiveStatus : std::uint8_t {
  kOk,                ///< value written
  kNoEvaluator,       ///< kStability without an evaluator function
  kEvaluationFailed,  ///< the evaluator returned false or a non-finite value
};

/// The value of `objective` at `kernel`. `evaluator` is read only for kStability (may be null
/// otherwise). `value` is written only on kOk. O(1) plus the evaluator.
[[nodiscard]] ObjectiveStatus objective_value(Objective objective, const stiffness::Output& kernel,
                                              const StabilityEvaluator* evaluator,
                                              kinematics::Scalar& value);

/// Short English name, e.g. "working stiffness".
[[nodiscard]] const char* to_string(Objective objective);

/// The unit of an objective's values: "N/mm", or "" (the rule file's) for kStability.
[[nodiscard]] const char* objective_unit(Objective objective);

}  // namespace stiffis::planner
