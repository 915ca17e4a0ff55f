#pragma once
// Rule files written from a fuzzy::System: FCL (the layout of IEC 61131-7, fuzzylite's shape
// spellings and the stiffis extensions) and MATLAB .fis, numbers in their shortest round-trip
// form. The readers are in stiffis::ruleformat (stiffis/ruleformat/fcl.h, fis.h).
// Contract: no heap (the caller owns the sink), no OS calls, no exceptions; re-entrant; linear
// in the System's contents. Errors: false with `error` saying why (it may carry numbers:
// stiffis/text/diagnostic.h writes them in).

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/ruleformat/sink.h>
#include <stiffis/ruleformat/units.h>

namespace stiffis::ruleformat {

/// Write `system` as FCL that load_fcl() reads back to an equal System (locations aside). Uses
/// the fuzzylite shape spellings and the extension keywords for what FCL cannot say. Checks the
/// System with fuzzy::validate() first. False if the System is malformed (nothing written) or
/// the sink refuses text (error says how many bytes it took; what it took stays there).
[[nodiscard]] bool write_fcl(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error);

/// As above, and the non-empty `units` in the comments `stiffis surface` reads back
/// (ruleformat/units.h); false, writing nothing, when a unit cannot be written so.
[[nodiscard]] bool write_fcl(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error,
                             const VariableUnits& units);

/// Write `system` as .fis that load_fis() reads back to an equal System (names of rule blocks
/// and locations aside). False on sink overflow (what the sink took stays there) or when the
/// System is malformed or cannot be expressed (then nothing is written).
[[nodiscard]] bool write_fis(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error);

/// As above, and the non-empty `units` in the comments `stiffis surface` reads back
/// (ruleformat/units.h); false, writing nothing, when a unit cannot be written so.
[[nodiscard]] bool write_fis(const fuzzy::System& system, TextSink& sink, fuzzy::Diagnostic& error,
                             const VariableUnits& units);

/// write_fcl() or write_fis(); kUnknown fails with a message.
[[nodiscard]] bool write(RuleFormat format, const fuzzy::System& system, TextSink& sink,
                         fuzzy::Diagnostic& error);

/// write() with the variables' units carried in comments (ruleformat/units.h), so that a
/// conversion keeps the axis labels of `stiffis surface`.
[[nodiscard]] bool write(RuleFormat format, const fuzzy::System& system, TextSink& sink,
                         fuzzy::Diagnostic& error, const VariableUnits& units);

}  // namespace stiffis::ruleformat
