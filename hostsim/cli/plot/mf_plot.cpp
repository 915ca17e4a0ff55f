#include "mf_plot.h"

#include <algorithm>
#include <cmath>

#include "../csv.h"
#include "../lint/term_shape.h"
#include "colormap.h"
#include "figure_frame.h"

namespace stiffis::cli::plot {

namespace {

struct VariableView {
  const fuzzy::Name* name;
  fuzzy::Range range;
  const fuzzy::Term* terms;
  std::size_t term_count;
};

VariableView view(const fuzzy::System& s, VariableRef v) {
  const auto i = static_cast<std::size_t>(v.index);
  if (v.is_output) {
    const auto& o = s.outputs[i];
    return {&o.name, o.range, o.terms.data(), o.term_count};
  }
  const auto& in = s.inputs[i];
  return {&in.name, in.range, in.terms.data(), in.term_count};
}

double sample_x(fuzzy::Range r, int k, int n) {
  const double lo = static_cast<double>(r.min);
  const double hi = static_cast<double>(r.max);
  return k == n - 1 ? hi : lo + (hi - lo) * k / (n - 1);
}

}  // namespace

VariableRef find_variable(const fuzzy::System& s, const std::string& name) {
  if (int i = s.find_input(name); i >= 0) return {false, i};
  if (int o = s.find_output(name); o >= 0) return {true, o};
  return {false, -1};
}

void draw_membership(Canvas& canvas, const fuzzy::System& s, VariableRef var,
                     const std::string& title, const std::string& subtitle,
                     const std::string& x_label, int samples) {
  const VariableView v = view(s, var);
  FrameSpec fs;
  fs.title = title;
  fs.footer = subtitle;
  fs.x_label = x_label;
  fs.y_label = "membership";
  fs.x_min = static_cast<double>(v.range.min);
  fs.x_max = static_cast<double>(v.range.max);
  fs.y_min = 0;
  fs.y_max = 1.12;  // head room for the term names above the peaks
  fs.y_tick_max = 1;
  fs.y_grid = true;
  fs.right_margin = 40;
  const FigureFrame frame(canvas, fs);
  frame.draw_background(canvas);
  const double lo = fs.x_min;
  for (std::size_t t = 0; t < v.term_count; ++t) {
    const auto& mf = v.terms[t].mf;
    const Rgb color = category_color(t);
    double peak_x = lo;
    double peak_mu = -1;
    if (mf.kind == fuzzy::MembershipKind::kSingleton) {
      peak_x = static_cast<double>(mf.params[0]);
      peak_mu = 1;
      canvas.line(frame.px(peak_x), frame.py(0), frame.px(peak_x), frame.py(1), color,
                  2.5 * frame.scale());
    } else {
      std::vector<Vertex> curve;
      double plateau_end = lo;
      for (int k = 0; k < samples; ++k) {
        const double x = sample_x(v.range, k, samples);
        const double mu = membership_at(s, mf, x);
        curve.push_back({frame.px(x), frame.py(mu)});
        if (mu > peak_mu + 1e-12) {
          peak_mu = mu;
          peak_x = x;
          plateau_end = x;
        } else if (std::fabs(mu - peak_mu) <= 1e-12) {
          plateau_end = x;
        }
      }
      peak_x = (peak_x + plateau_end) / 2;  // middle of a flat top (trapezoid, shoulder)
      canvas.polyline(curve, color, 2.5 * frame.scale());
    }
    // The term's name just above its peak, kept inside the plot area.
    const std::string name(v.terms[t].name.view());
    const double w = canvas.text_width(name, frame.label_font());
    double x = frame.px(peak_x);
    x = std::clamp(x, frame.left() + w / 2 + 4 * frame.scale(),
                   frame.right() - w / 2 - 4 * frame.scale());
    canvas.text(x, frame.py(std::min(peak_mu, 1.0)) - 7 * frame.scale(), name,
                {frame.label_font(), Anchor::kMiddle, color, /*bold=*/true, false});
  }
  frame.draw_axes(canvas);
}

void write_membership_csv(std::ostream& os, const fuzzy::System& s, VariableRef var, int samples) {
  const VariableView v = view(s, var);
  CsvWriter w(os);
  w.field(v.name->view());
  for (std::size_t t = 0; t < v.term_count; ++t) w.field(v.terms[t].name.view());
  w.end_row();
  for (int k = 0; k < samples; ++k) {
    const double x = sample_x(v.range, k, samples);
    w.field(x);
    for (std::size_t t = 0; t < v.term_count; ++t) w.field(membership_at(s, v.terms[t].mf, x));
    w.end_row();
  }
}

}  // namespace stiffis::cli::plot
