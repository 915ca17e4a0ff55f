#pragma once
// Membership-function plots (MATLAB plotmf): every term of one variable over its range, each
// labelled at its peak; or the same curves as CSV.

#include <ostream>
#include <string>

#include <stiffis/fuzzy/system.h>
#include "canvas.h"

namespace stiffis::cli::plot {

/// A variable of a System: input or output, by index.
struct VariableRef {
  bool is_output = false;  ///< false: inputs[index]
  int index = 0;           ///< index into inputs or outputs
};

/// Find input or output `name` (case-insensitive; inputs first). nullopt-like: index -1.
[[nodiscard]] VariableRef find_variable(const fuzzy::System& system, const std::string& name);

/// Draw the membership functions of `var` (`samples` points per curve; singletons as spikes).
void draw_membership(Canvas& canvas, const fuzzy::System& system, VariableRef var,
                     const std::string& title, const std::string& subtitle,
                     const std::string& x_label, int samples);

/// CSV: header `VARIABLE,term1,term2,...`, `samples` rows across the range, %.17g.
void write_membership_csv(std::ostream& out, const fuzzy::System& system, VariableRef var,
                          int samples);

}  // namespace stiffis::cli::plot
