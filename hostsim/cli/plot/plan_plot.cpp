#include "plan_plot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "colormap.h"
#include "figure_frame.h"

namespace stiffis::cli::plot {

namespace {

// One polyline per run of finite values, so a point without a value leaves a gap.
void draw_series(Canvas& canvas, const FigureFrame& frame, const std::vector<double>& values,
                 Rgb color, bool dashed) {
  std::vector<Vertex> run;
  const auto flush = [&] {
    if (run.size() == 1) run.push_back(run.front());
    if (!run.empty()) canvas.polyline(run, color, 2.2 * frame.scale(), 1, dashed);
    run.clear();
  };
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      flush();
      continue;
    }
    run.push_back({frame.px(static_cast<double>(i)), frame.py(values[i])});
  }
  flush();
}

}  // namespace

void draw_plan(Canvas& canvas, const PlanFigure& figure) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const auto* series : {&figure.plan, &figure.baseline}) {
    for (double v : *series) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  const double pad = hi > lo ? 0.08 * (hi - lo) : std::max(1.0, 0.05 * std::abs(hi));
  FrameSpec fs;
  fs.title = figure.title;
  fs.footer = figure.subtitle;
  fs.x_label = "path point";
  fs.y_label = figure.y_label;
  fs.x_min = 0;
  fs.x_max = std::max<double>(
      1, static_cast<double>(std::max(figure.plan.size(), figure.baseline.size())) - 1);
  fs.y_min = lo - pad;
  fs.y_max = hi + 2.5 * pad;  // room for the legend
  fs.y_grid = true;
  const FigureFrame frame(canvas, fs);
  frame.draw_background(canvas);
  const Rgb plan_color = category_color(0);
  const Rgb baseline_color = category_color(1);
  draw_series(canvas, frame, figure.baseline, baseline_color, true);
  draw_series(canvas, frame, figure.plan, plan_color, false);
  // Legend, top left inside the plot area.
  const double x = frame.left() + 14 * frame.scale();
  double y = frame.top() + 22 * frame.scale();
  for (const auto& [label, color, dashed] :
       {std::tuple{"plan", plan_color, false}, std::tuple{"baseline", baseline_color, true}}) {
    canvas.polyline({{x, y - 5 * frame.scale()}, {x + 30 * frame.scale(), y - 5 * frame.scale()}},
                    color, 2.2 * frame.scale(), 1, dashed);
    canvas.text(x + 38 * frame.scale(), y, label, {frame.label_font(), Anchor::kStart, kInk});
    y += 22 * frame.scale();
  }
  frame.draw_axes(canvas);
}

}  // namespace stiffis::cli::plot
