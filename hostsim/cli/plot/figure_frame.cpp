#include "figure_frame.h"

#include <algorithm>

#include "axis_ticks.h"

namespace stiffis::cli::plot {

namespace {

double step_of(const std::vector<double>& ticks) {
  return ticks.size() >= 2 ? ticks[1] - ticks[0] : 1.0;
}

}  // namespace

FigureFrame::FigureFrame(const Canvas& canvas, FrameSpec spec) : spec_(std::move(spec)) {
  scale_ = canvas.height() / 675.0;
  // Room on the left for the widest y tick label plus the rotated axis label.
  const auto ticks = nice_ticks(spec_.y_min, std::min(spec_.y_max, spec_.y_tick_max), 6);
  double widest = 0;
  for (double t : ticks) {
    widest = std::max(widest, canvas.text_width(tick_label(t, step_of(ticks)), tick_font()));
  }
  left_ = 18 * scale_ + label_font() + 12 * scale_ + widest + 10 * scale_;
  right_ = canvas.width() - spec_.right_margin * scale_;
  top_ = (spec_.subtitle.empty() ? 60 : 82) * scale_;
  bottom_ = canvas.height() - 72 * scale_;
}

double FigureFrame::px(double x) const {
  return left_ + (x - spec_.x_min) / (spec_.x_max - spec_.x_min) * (right_ - left_);
}

double FigureFrame::py(double y) const {
  return bottom_ - (y - spec_.y_min) / (spec_.y_max - spec_.y_min) * (bottom_ - top_);
}

void FigureFrame::draw_background(Canvas& canvas) const {
  const double centre = (left_ + right_) / 2;
  canvas.text(centre, 34 * scale_, spec_.title,
              {20 * scale_, Anchor::kMiddle, kInk, /*bold=*/true, false});
  if (!spec_.subtitle.empty()) {
    double size = 12.5 * scale_;
    while (size > 8 * scale_ && canvas.text_width(spec_.subtitle, size) > canvas.width() - 16) {
      size -= 0.5 * scale_;
    }
    canvas.text(canvas.width() / 2, 60 * scale_, spec_.subtitle, {size, Anchor::kMiddle, kMuted});
  }
  if (!spec_.footer.empty()) {
    canvas.text(canvas.width() - 8 * scale_, canvas.height() - 8 * scale_, spec_.footer,
                {10 * scale_, Anchor::kEnd, kMuted});
  }
  if (spec_.y_grid) {
    for (double t : nice_ticks(spec_.y_min, std::min(spec_.y_max, spec_.y_tick_max), 6)) {
      canvas.line(left_, py(t), right_, py(t), kGrid, 1 * scale_);
    }
  }
}

void FigureFrame::draw_axes(Canvas& canvas) const {
  const double tick = 6 * scale_;
  const double stroke = 1.2 * scale_;
  canvas.polyline(
      {{left_, top_}, {right_, top_}, {right_, bottom_}, {left_, bottom_}, {left_, top_}}, kInk,
      stroke);
  const auto xt = nice_ticks(spec_.x_min, spec_.x_max, 7);
  for (double t : xt) {
    const double x = px(t);
    canvas.line(x, bottom_, x, bottom_ + tick, kInk, stroke);
    canvas.text(x, bottom_ + tick + tick_font() + 4 * scale_, tick_label(t, step_of(xt)),
                {tick_font(), Anchor::kMiddle, kInk});
  }
  const auto yt = nice_ticks(spec_.y_min, std::min(spec_.y_max, spec_.y_tick_max), 6);
  for (double t : yt) {
    const double y = py(t);
    canvas.line(left_ - tick, y, left_, y, kInk, stroke);
    canvas.text(left_ - tick - 4 * scale_, y + tick_font() * 0.36, tick_label(t, step_of(yt)),
                {tick_font(), Anchor::kEnd, kInk});
  }
  canvas.text((left_ + right_) / 2, canvas.height() - 20 * scale_, spec_.x_label,
              {label_font(), Anchor::kMiddle, kInk});
  canvas.text(18 * scale_ + label_font() * 0.8, (top_ + bottom_) / 2, spec_.y_label,
              {label_font(), Anchor::kMiddle, kInk, false, /*vertical=*/true});
}

}  // namespace stiffis::cli::plot
