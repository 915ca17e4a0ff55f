#pragma once
// The figure of `stiffis plan`: the objective along the path for the plan and for the baseline,
// two lines over the point index, with a legend.

#include <string>
#include <vector>

#include "canvas.h"

namespace stiffis::cli::plot {

/// What the plan figure shows; a NaN value is a point without a value (a gap in its line).
struct PlanFigure {
  std::string title;             ///< top line
  std::string subtitle;          ///< footer (the command's figures)
  std::string y_label;           ///< objective and unit
  std::vector<double> plan;      ///< objective per point, plan
  std::vector<double> baseline;  ///< objective per point, baseline
};

/// Draws both lines over the point index (0 .. n - 1).
void draw_plan(Canvas& canvas, const PlanFigure& figure);

}  // namespace stiffis::cli::plot
