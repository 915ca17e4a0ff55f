#pragma once
// Control surfaces (MATLAB gensurf): one output over a grid of two inputs, the other inputs held
// fixed; drawn as a viridis heat map with contour lines and a colour bar, or written as CSV.

#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <stiffis/fuzzy/system.h>
#include "canvas.h"

namespace stiffis::cli::plot {

/// What to compute.
struct SurfaceSpec {
  int x_input = 0;           ///< input on the horizontal axis
  int y_input = 1;           ///< input on the vertical axis
  int output = 0;            ///< output shown
  std::vector<double> held;  ///< value of every input (x and y entries are ignored)
  int grid = 41;             ///< points per axis, range ends included (>= 2)
};

/// The evaluated grid. z[j * xs.size() + i] is the output at (xs[i], ys[j]).
struct SurfaceGrid {
  std::vector<double> xs;          ///< x values, ascending
  std::vector<double> ys;          ///< y values, ascending
  std::vector<double> z;           ///< output values
  std::vector<std::string> flags;  ///< per point: "" or eval's flag words
  std::size_t no_rule_fired = 0;   ///< points where no rule fired (the default was used)
  std::size_t zero_area = 0;       ///< points where rules fired but their set missed every sample
};

/// Evaluate the surface (a fresh reset() before every point, so DEFAULT := NC cannot leak
/// between points).
[[nodiscard]] SurfaceGrid compute_surface(const fuzzy::System& system, const SurfaceSpec& spec);

/// Labels of a figure.
struct SurfaceText {
  std::string title;     ///< e.g. "stability over stiffness and deformation"
  std::string subtitle;  ///< held inputs, defuzzifier
  std::string footer;    ///< small print: file, grid
  std::string x_label;   ///< with unit
  std::string y_label;   ///< with unit
  std::string z_label;   ///< colour bar label, with unit
};

/// Draw the heat map, contours at the colour-bar ticks and the colour bar. The colour scale is
/// the output's whole range, so surfaces of one system compare at a glance.
void draw_surface(Canvas& canvas, const fuzzy::System& system, const SurfaceSpec& spec,
                  const SurfaceGrid& grid, const SurfaceText& text);

/// CSV: header `X,Y,OUTPUT,flags`, one row per grid point (x fastest), %.17g.
void write_surface_csv(std::ostream& out, const fuzzy::System& system, const SurfaceSpec& spec,
                       const SurfaceGrid& grid);

}  // namespace stiffis::cli::plot
