#pragma once
// Loading a rule file for the cycle, off the cycle: read the file, parse it as FCL or .fis (by
// extension), bind its inputs to kernel quantities and find the stability output. Runs at
// start-up and on SIGHUP in the main (non-real-time) thread. Reading the file allocates (its
// text); everything after it, from the text in memory to the published rule set, does not
// unless the text is refused (the error message does).

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include <stiffis/cycle/rule_set.h>
#include "loop/rule_exchange.h"

namespace stiffis::firmware {

/// Everything a rule file is bound with (from the config), and where the config said it: a
/// binding error is the config's as much as the rule file's, so its message names both.
struct RuleBindings {
  std::span<const cycle::Binding> bindings;      ///< fuzzy input -> kernel quantity
  std::string_view stability_output;             ///< output published as RESULT stability
  std::string_view config_file;                  ///< the config's path ("" when none)
  std::span<const std::uint32_t> binding_lines;  ///< config line of each binding (0: default)
  std::uint32_t stability_output_line = 0;       ///< config line of stability_output (0: default)
};

/// Load `path` into `out` (its generation is left alone). On failure returns false and fills
/// `error` with one compiler-style line: `FILE:LINE:COL: error: ...` for a parse or validation
/// error (from ruleformat); for a binding problem, the place of the mistake first (the config's
/// `CONFIG:LINE` of input.NAME or stability_output, or the rule file's `FILE:LINE:COL` of an
/// unbound input or of the output's terms), then the other file; `FILE: error: cannot read rule
/// file: <reason>` for I/O (hostio::read_file: bounded, "is a directory", errno text). `out`
/// is then unspecified: load into a spare, never the live set.
[[nodiscard]] bool load_rule_set(const std::string& path, const RuleBindings& bindings,
                                 cycle::RuleSet& out, std::string& error);

/// load_rule_set() of rule text already in memory: `text` is the contents of `path`, which names
/// the format (by extension) and the file in messages. No heap unless it fails.
[[nodiscard]] bool load_rule_text(const std::string& path, std::string_view text,
                                  const RuleBindings& bindings, cycle::RuleSet& out,
                                  std::string& error);

/// A hot reload (SIGHUP): load `path` into `staging` (the reloader's own RuleSet, allocated at
/// start-up) and, only if it loads, copy it into the exchange's spare and publish it. A rejected
/// file never touches the exchange: loading straight into spare() would reclaim a reload that
/// was published but not adopted yet, and a bad file right after a good one would lose both.
[[nodiscard]] bool reload_rule_set(const std::string& path, const RuleBindings& bindings,
                                   cycle::RuleSet& staging, RuleExchange& exchange,
                                   std::string& error);

/// reload_rule_set() of rule text already in memory (see load_rule_text()). No heap unless the
/// text is refused.
[[nodiscard]] bool reload_rule_text(const std::string& path, std::string_view text,
                                    const RuleBindings& bindings, cycle::RuleSet& staging,
                                    RuleExchange& exchange, std::string& error);

}  // namespace stiffis::firmware
