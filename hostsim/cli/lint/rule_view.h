#pragma once
// Readable views of a rule: its antecedent as FCL-like text (for `check` messages and
// `eval --explain`) and, when it is a plain conjunction, as one term per input (for the grid
// checks: coverage, duplicates, trends).

#include <optional>
#include <string>
#include <vector>

#include <stiffis/fuzzy/system.h>

namespace stiffis::cli {

/// Value of Conjunction::term for an input the rule does not mention (matches every term).
inline constexpr int kAnyTerm = -1;

/// A rule antecedent of the form `a IS t1 AND b IS t2 ...`: each input at most once, no NOT, OR
/// or hedge. term[i] is the term index of input i, or kAnyTerm.
struct Conjunction {
  std::vector<int> term;  ///< one entry per input of the system
  bool operator==(const Conjunction&) const = default;
};

/// The conjunction form of `rule`, or nullopt if its antecedent uses NOT, OR, a hedge or names an
/// input twice.
[[nodiscard]] std::optional<Conjunction> as_conjunction(const fuzzy::System& system,
                                                        const fuzzy::Rule& rule);

/// "stiffness IS low AND (deformation IS NOT high OR damping IS very low)".
[[nodiscard]] std::string antecedent_text(const fuzzy::System& system, const fuzzy::Rule& rule);
/// "stability IS high" (comma-separated when several), with " WITH 0.5" when weight < 1.
[[nodiscard]] std::string consequent_text(const fuzzy::System& system, const fuzzy::Rule& rule);
/// "IF <antecedent> THEN <consequent>".
[[nodiscard]] std::string rule_text(const fuzzy::System& system, const fuzzy::Rule& rule);
/// The conjunction as "stiffness IS medium AND deformation IS high AND damping IS medium".
[[nodiscard]] std::string conjunction_text(const fuzzy::System& system, const Conjunction& c);
/// The rule's number as the file gives it (`RULE n`), or its 1-based position when unnumbered.
[[nodiscard]] int rule_label(const fuzzy::System& system, std::size_t rule_index);

}  // namespace stiffis::cli
