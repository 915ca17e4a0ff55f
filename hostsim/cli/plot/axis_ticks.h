#pragma once
// "Nice" axis ticks (1, 2, 2.5, 5 x 10^k steps) and their labels, as plotting libraries choose
// them: labels never carry more digits than the step needs.

#include <string>
#include <vector>

namespace stiffis::cli::plot {

/// Tick values inside [lo, hi] (inclusive, with a tolerance of 1e-9 of the span), about
/// `target` of them (at least 2 unless the span is zero).
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int target = 6);

/// A tick label with just enough decimals for the tick step (e.g. 0.015 with step 0.005).
[[nodiscard]] std::string tick_label(double value, double step);

}  // namespace stiffis::cli::plot
