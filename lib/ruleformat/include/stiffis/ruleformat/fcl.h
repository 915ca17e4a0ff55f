#pragma once
// IEC 61131-7 Fuzzy Control Language: read a rule file into a fuzzy::System. The writer, which
// formats numbers, is in stiffis::text (stiffis/text/rule_writer.h).
//
//   static fuzzy::System system;     // large (docs/engine.md): static or long-lived storage
//   fuzzy::Diagnostic error;
//   if (!ruleformat::load_fcl(text, system, error)) report(format_diagnostic(...));
//
// Contract of the functions here:
//   memory   no heap, no globals; the caller owns the text, the System and the sink's buffer.
//            The reader recurses only into nested conditions, at most 32 levels of parentheses
//            and NOT, so its stack use is bounded whatever the text.
//   cost     reader: linear in the text's bytes (each name is looked up among at most the
//            capacities of stiffis/fuzzy/capacity.h); writer: linear in the System's contents.
//   threads  re-entrant: any number of threads may read or write different Systems at once.
//   errors   no exceptions, no OS calls: false, with `error` naming the first problem at its
//            line and column; nothing is skipped, truncated or guessed.
//   units    numbers are read and written as given (shortest round-trip decimal); units of
//            variables live in comments (stiffis/ruleformat/units.h).
//
// What is read (keywords case-insensitive; comments (* *), /* */ and //):
//   FUNCTION_BLOCK [name] ... END_FUNCTION_BLOCK
//   VAR_INPUT / VAR_OUTPUT:  name : REAL [RANGE := (min .. max)] ;   ... END_VAR
//   FUZZIFY / DEFUZZIFY name:  RANGE := (min .. max);  TERM t := <shape>;  ... END_(DE)FUZZIFY
//     <shape>: a number (singleton) | point list (x, y) (x, y) ... |
//       jFuzzyLogic: trian a b c | trape a b c d | gauss mean sigma | gbell a b mean |
//                    sigm gain center
//       fuzzylite:   Triangle a b c | Trapezoid a b c d | Gaussian mean sigma |
//                    GaussianProduct mean1 sigma1 mean2 sigma2 | Bell center width slope |
//                    Sigmoid inflection slope | Discrete x y x y ... | Constant v (singleton)
//   DEFUZZIFY also: METHOD : COG | COGS | COA | LM | RM | MM | COG_EXACT (extension);
//     DEFAULT := value | NC | nan (nan = no default: range midpoint, as MATLAB);
//     ACCU : ... (fuzzylite places it here); extensions RESOLUTION := N (sample points, both
//     ends included) and WEIGHTING := POINT | TRAPEZOID | MIDPOINT
//     (fuzzy::SampleWeighting: MATLAB, Octave, fuzzylite).
//   RULEBLOCK name:  AND : MIN|PROD|BDIF;  OR : MAX|ASUM|PROBOR|BSUM;  ACT : MIN|PROD;
//     ACCU : MAX|BSUM|NSUM|ASUM|PROBOR;
//     RULE n : IF <cond> THEN out IS [NOT] [hedge] t {, out IS t} [WITH w] ;
//     <cond>: `x IS [NOT] [hedge] t`, NOT, AND (binds tighter), OR, parentheses;
//     hedges: somewhat (mu^0.5), very (mu^2), very very (mu^4), extremely (mu^3, as Octave's
//     .fis code; fuzzylite's `extremely` is a different curve). The `;` after a rule may be
//     omitted before RULE / END_RULEBLOCK, as fuzzylite writes it, but only by every rule of
//     the file: a mix is a forgotten ';', reported where it belongs.
//   Names may not be keywords or hedges (NOT, IS, very, any, ...: the reader names the word).
//   Missing OR / AND take the De Morgan dual of the other (MIN-MAX, PROD-ASUM, BDIF-BSUM).
//   A variable without RANGE (optional in IEC 61131-7) gets the hull of its terms' supports when
//   they are all finite (points, triangles, trapezoids, singletons); otherwise it is an error.
//   The writer always writes RANGE.
//
// Every error (lexical, syntactic, semantic, capacity) stops the load and fills `error` with
// the line and column of the offending token; nothing is skipped or truncated. The loader calls
// fuzzy::validate() last.

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/sink.h>
#include <stiffis/ruleformat/units.h>

#include <string_view>

namespace stiffis::ruleformat {

/// Parse FCL `text` into `out` (fully overwritten). True on success; on failure `out` is
/// unspecified and `error` names the first problem. A text over kMaxRuleTextBytes (text.h) is
/// refused before it is read.
[[nodiscard]] bool load_fcl(std::string_view text, fuzzy::System& out, fuzzy::Diagnostic& error);

}  // namespace stiffis::ruleformat
