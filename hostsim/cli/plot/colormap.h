#pragma once
// Colours of the figures: viridis for values (perceptually uniform, readable in grey and by most
// colour-blind readers) and a categorical palette for curves.

#include <cstddef>

#include "canvas.h"

namespace stiffis::cli::plot {

/// Viridis at t in [0, 1] (clamped), linear between matplotlib's 11 published stops.
[[nodiscard]] Rgb viridis(double t);

/// The i-th colour of a 10-colour categorical palette (cycles).
[[nodiscard]] Rgb category_color(std::size_t i);

}  // namespace stiffis::cli::plot
