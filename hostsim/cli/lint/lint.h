#pragma once
// The rule-base checks of `stiffis check`, over a loaded (already valid) fuzzy::System. Each
// finding carries the source location of the construct it is about, so the caller prints
// compiler-style `FILE:LINE:COL: warning: message [check]` lines.
//
// Checks (all warnings: the file loads and runs, but probably not as its author meant):
//   unused-term          a term no rule mentions (input) or concludes (output)
//   coverage-hole        an interval of an input's range where every term's membership < 0.01
//                        (scanned at 10001 evenly spaced points)
//   duplicate            two rules with the same antecedent and the same conclusions
//   contradiction        two rules with the same antecedent concluding different terms of an output
//   missing-combination  for a rule base of plain conjunctions (each input at most once, no NOT,
//                        OR or hedge; an input left out matches all its terms), each combination of
//                        one term per input that no rule with a conclusion on an output covers
//   trend                with declared trends: two conjunction rules that differ only in one input,
//                        by one step between adjacent terms (terms ordered by position on the
//                        axis), whose conclusions on the output move against the declared direction
//                        (output terms ordered by position too)
//   no-rules             the system has no rules (the firmware refuses it)
//   default-range        an output's DEFAULT outside its range (the firmware refuses it)
//   narrow-term          a term of a sampled output narrower than two sample steps: it can fall
//                        between the samples, so a rule firing it gives the default

#include <string>
#include <vector>

#include <stiffis/fuzzy/system.h>
#include "trend_spec.h"

namespace stiffis::cli {

/// One lint finding.
struct Finding {
  fuzzy::SourceLocation where{};   ///< construct the finding is about (line 0: whole file)
  std::string message;             ///< one line, names rules by number and line
  std::string check;               ///< the check's name, e.g. "contradiction"
  std::vector<std::size_t> rules;  ///< indices (file order) of the rules it is about, if any
};

/// Options of lint().
struct LintOptions {
  std::vector<Trend> trends;              ///< declared trends (empty: no trend check)
  double coverage_threshold = 0.01;       ///< membership below which a point is uncovered
  int coverage_samples = 10001;           ///< scan points per input range
  std::size_t max_missing_reported = 64;  ///< missing combinations listed before "... more"
};

/// Run every check. Findings are ordered by check (as listed above), then by file position.
[[nodiscard]] std::vector<Finding> lint(const fuzzy::System& system, const LintOptions& options);

}  // namespace stiffis::cli
