#pragma once
// Rule files for the `stiffis` subcommands: read a file into memory, load it as FCL or .fis by
// its extension, and turn load errors into compiler-style diagnostics with the source line:
//
//   rules/x.fcl:12:20: error: unknown term 'hihg' of input 'stiffness'
//      12 |   RULE 3 : IF stiffness IS hihg THEN stability IS less;
//         |                            ^
//
// Host tool: std::string, files and exceptions are fine here (the loaders themselves are lib/).

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/ruleformat.h>

namespace stiffis::cli {

/// A rule file that could not be read or loaded. what() is the full diagnostic (one or more
/// lines, each `FILE:LINE:COL: error: ...`, plus the source excerpt), ending in '\n'.
class RuleFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A loaded rule file. The System is on the heap (it is tens of KB).
struct RuleFile {
  std::string path;                       ///< as given on the command line
  std::string text;                       ///< the file's bytes
  ruleformat::RuleFormat format{};        ///< by extension
  std::unique_ptr<fuzzy::System> system;  ///< the loaded, validated System
};

/// The format for `path`'s extension; UsageError "FILE: unknown rule-file extension ..." when it
/// is neither .fcl nor .fis (case-insensitive).
[[nodiscard]] ruleformat::RuleFormat rule_format_for(const std::string& path);

/// Read the whole file (hostio::read_file, at most hostio::kRuleFileLimit); RuleFileError
/// "FILE: error: cannot read: <reason>" ("is a directory", an errno text, the size limit).
[[nodiscard]] std::string read_file(const std::string& path);

/// Read and load `path`. Throws UsageError for an unknown extension, RuleFileError otherwise.
[[nodiscard]] RuleFile load_rule_file(const std::string& path);

/// Load `text` as the rules of `path` (format by its extension, messages naming it), as
/// load_rule_file() loads what it read. Throws as load_rule_file().
[[nodiscard]] RuleFile load_rule_text(const std::string& path, std::string text);

/// `FILE:LINE:COL: SEVERITY: MESSAGE` (`FILE:` alone when the line is 0), ending in '\n'; with
/// `excerpt` and a location inside `text`, followed by the source line and a caret under the
/// column.
[[nodiscard]] std::string format_located(const std::string& path, std::string_view text,
                                         fuzzy::SourceLocation where, std::string_view severity,
                                         std::string_view message, bool excerpt);

/// The rules of `in` as the text of `format` (write_rule_text(), rule_writer.h). Throws
/// RuleFileError "FILE: error: <writer's message>" when the format cannot express the System or a
/// unit.
[[nodiscard]] std::string write_rules(const RuleFile& in, ruleformat::RuleFormat format,
                                      const std::string& path_for_messages);

}  // namespace stiffis::cli
