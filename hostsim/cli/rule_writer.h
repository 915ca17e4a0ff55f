#pragma once
// The text `stiffis convert` writes for a System: the ruleformat writer of the target format
// over a growing string, with the variables' units that the source text's comments state (the
// ones `surface` labels its axes with), so that a conversion keeps them. Shared by `convert`
// (through rule_file.h) and the studio's WebAssembly core, hence no exceptions and no files.
// Host code: allocates the string. Cost: linear in the source text and the written text.

#include <string>
#include <string_view>

#include <stiffis/fuzzy/diagnostic.h>
#include <stiffis/fuzzy/system.h>
#include <stiffis/ruleformat/ruleformat.h>
#include <stiffis/text/rule_writer.h>

namespace stiffis::cli {

/// Write `system` as `format` into `out` (replacing it), units taken from `source_text` (the
/// text `system` was loaded from; empty for none). False, with the writer's message in `error`,
/// when the format cannot express the System or a unit; `out` is then unspecified.
[[nodiscard]] bool write_rule_text(std::string_view source_text, const fuzzy::System& system,
                                   ruleformat::RuleFormat format, std::string& out,
                                   fuzzy::Diagnostic& error);

}  // namespace stiffis::cli
