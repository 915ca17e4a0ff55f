#pragma once
// The aggregated fuzzy set of an output after an evaluation, for the rule viewer: every fired
// rule's conclusion shaped by its strength (ACT) and combined as its block says (ACCU), sampled
// where the output's sampled defuzzifiers sample. From the public engine API only (the report's
// rule strengths and fuzzy::consequent_membership), so it draws what the semantics define; the
// engine's own fast paths are not reused. Host code: allocates the result. Cost: O(samples x
// fired rules) membership evaluations.

#include <cstddef>
#include <vector>

#include <stiffis/fuzzy/engine.h>

namespace stiffis::studio {

/// The abscissae of output `out`'s samples: sample_count points with both ends, or (weighting
/// kMidpoint) the centres of sample_count cells.
[[nodiscard]] std::vector<double> output_samples(const fuzzy::OutputVariable& out);

/// Membership of output `output`'s aggregated set at each of `xs`, from `report` (the last
/// evaluation of `system`). NSUM is shown normalised (divided by max(1, its largest sample)),
/// as IEC 61131-7 defines it; the engine skips that constant factor, which cancels.
[[nodiscard]] std::vector<double> aggregated_set(const fuzzy::System& system,
                                                 const fuzzy::EvalReport& report,
                                                 std::size_t output, const std::vector<double>& xs);

}  // namespace stiffis::studio
