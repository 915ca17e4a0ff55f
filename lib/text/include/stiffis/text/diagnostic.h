#pragma once
// A Diagnostic as a host prints it: its numbers written in (the core keeps them as values, see
// stiffis/fuzzy/diagnostic.h), then compiler style, `FILE:LINE:COL: error: MESSAGE`.
// Contract: no heap, no OS calls, no exceptions; re-entrant (writes only its arguments);
// O(message length).
//
//   fuzzy::Diagnostic error;
//   if (!fuzzy::validate(system, error)) text::render_numbers(error);   // then error.message()
//   char line[256];
//   fputs(ruleformat::format_diagnostic(path, error, line).data(), stderr);   // renders a copy

#include <stiffis/fuzzy/diagnostic.h>

#include <span>
#include <string_view>

namespace stiffis::text {

/// Writes each number of `error` over its '#', as the printf conversion its style names would
/// have, and cuts the result with "..." at Diagnostic::kMaxMessage as set() cuts: message() is
/// then byte for byte what one vsnprintf of the whole message makes. Leaves no number behind,
/// so a second call changes nothing.
void render_numbers(fuzzy::Diagnostic& error);

}  // namespace stiffis::text

namespace stiffis::ruleformat {

/// `FILE:LINE:COL: error: MESSAGE` (or `FILE: error: MESSAGE` when the diagnostic has no line)
/// into `buffer`, NUL-terminated, cut to fit; returns the text written (without the NUL), empty
/// for an empty buffer. MESSAGE has the numbers written in (render_numbers() on a copy).
std::string_view format_diagnostic(std::string_view file_name, const fuzzy::Diagnostic& error,
                                   std::span<char> buffer);

}  // namespace stiffis::ruleformat
