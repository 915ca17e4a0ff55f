#pragma once
// MATLAB Fuzzy Logic Toolbox `.fis` files: read into a fuzzy::System (the writer is in
// stiffis::text: stiffis/text/rule_writer.h).
//
// Contract: as stiffis/ruleformat/fcl.h (memory: no heap, caller-owned text, System and sink;
// cost: linear in the text or the System; threads: re-entrant; errors: false with the first
// problem at its line and column, no exceptions, no OS calls). The reader does not recurse.
//
// Read: [System] Name, Type ('mamdani' only), Version, NumInputs, NumOutputs, NumRules,
// AndMethod min|prod|bounded_difference, OrMethod max|probor|bounded_sum, ImpMethod min|prod,
// AggMethod max|probor|bounded_sum|normalized_sum, DefuzzMethod centroid|bisector|mom|som|lom;
// [InputN]/[OutputN] Name, Range=[min max], NumMFs, MFk='name':'type',[params] with trimf [a b c],
// trapmf [a b c d], gaussmf [sigma c], gauss2mf [sigma1 c1 sigma2 c2], gbellmf [a b c],
// sigmf [a c], discretemf [x1 y1 x2 y2 ...] (fuzzylite's point list); [Rules] one rule a line:
// `i1 i2 ..., o1 ... (weight) : connective` with 0 = don't care, negative = NOT, and the hedge
// as the fraction (.05 somewhat, .2 very, .3 extremely, .4 very very, as Octave's toolkit);
// connective 1 = AND, 2 = OR. Lines starting with % or # are comments. Rule k gets number k.
// MATLAB's AggMethod 'sum' (unbounded) is refused with a message: the engine has no such
// aggregation.
//
// Write: the same layout. A System that .fis cannot express is refused with a message naming
// what (more than one rule block, a rule mixing AND and OR or using parentheses or NOT on a
// group, an input used twice in a rule, singletons, weighted average, DEFAULT values, sample
// counts other than 101 or non-point weighting); nothing is silently dropped.

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/sink.h>
#include <stiffis/ruleformat/units.h>

#include <string_view>

namespace stiffis::ruleformat {

/// Parse .fis `text` into `out` (fully overwritten). True on success; on failure `out` is
/// unspecified and `error` names the first problem with its line and column. A text over
/// kMaxRuleTextBytes (text.h) is refused before it is read.
[[nodiscard]] bool load_fis(std::string_view text, fuzzy::System& out, fuzzy::Diagnostic& error);

}  // namespace stiffis::ruleformat
