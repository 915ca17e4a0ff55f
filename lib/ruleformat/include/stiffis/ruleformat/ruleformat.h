#pragma once
// Format-independent loading: pick FCL or .fis by file extension and load. Contract as
// stiffis/ruleformat/fcl.h: no heap (the caller owns every buffer), no OS calls, no exceptions,
// re-entrant; cost as the format's reader. Writing and printing a Diagnostic with its numbers
// are in stiffis::text (stiffis/text/rule_writer.h, stiffis/text/diagnostic.h):
//
//   char message[256];
//   if (!ruleformat::load(ruleformat::format_of(path), text, system, error))
//     fputs(ruleformat::format_diagnostic(path, error, message).data(), stderr);
//   // -> rules/x.fcl:12:20: error: unknown term 'hihg' of input 'stiffness'

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/fcl.h>
#include <stiffis/ruleformat/fis.h>
#include <stiffis/ruleformat/sink.h>

#include <cstdint>
#include <span>
#include <string_view>

namespace stiffis::ruleformat {

enum class RuleFormat : std::uint8_t {
  kUnknown,  ///< neither extension
  kFcl,      ///< IEC 61131-7 FCL (`.fcl`)
  kFis,      ///< MATLAB Fuzzy Logic Toolbox (`.fis`)
};

/// The format named by `file_name`'s extension (case-insensitive), or kUnknown. O(1).
[[nodiscard]] RuleFormat format_of(std::string_view file_name);

/// load_fcl() or load_fis(); kUnknown fails with a message naming the accepted extensions.
[[nodiscard]] bool load(RuleFormat format, std::string_view text, fuzzy::System& out,
                        fuzzy::Diagnostic& error);

}  // namespace stiffis::ruleformat
