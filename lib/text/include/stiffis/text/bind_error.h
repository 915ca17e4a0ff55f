#pragma once
// The message of a failed cycle::bind_rules(), for a person (the firmware's log, the CLI).
// Contract: no heap, no OS calls, no exceptions; re-entrant; O(message length).

#include <stiffis/cycle/rule_set.h>

#include <cstddef>
#include <span>
#include <string_view>

namespace stiffis::cycle {

/// One-line English message for a failed bind, naming the input/output/binding involved, e.g.
/// "rule file input 'pressure' is not bound to a quantity (add input.pressure = ...)".
/// snprintf semantics: returns the length the full message needs.
int format_bind_error(const BindReport& report, std::span<const Binding> bindings,
                      std::string_view stability_output, const RuleSet& rules, char* buffer,
                      std::size_t buffer_size);

}  // namespace stiffis::cycle
