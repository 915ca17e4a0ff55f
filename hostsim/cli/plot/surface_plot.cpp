#include "surface_plot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <stiffis/fuzzy/engine.h>
#include "../csv.h"
#include "axis_ticks.h"
#include "colormap.h"
#include "figure_frame.h"

namespace stiffis::cli::plot {

namespace {

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    v[static_cast<std::size_t>(i)] = i == n - 1 ? hi : lo + (hi - lo) * i / (n - 1);
  }
  return v;
}

std::string name_of(const fuzzy::Name& n) {
  return std::string(n.view());
}

// append() only: GCC 12 reports a false -Wrestrict on `"x" + std::string` chains.
void add_flag(std::string& flags, std::string_view word, std::string_view variable) {
  if (!flags.empty()) flags.push_back('|');
  flags.append(word).append(":").append(variable);
}

// Marching squares: the segments where the bilinear surface crosses `level`, in pixels.
void contour(Canvas& canvas, const FigureFrame& frame, const SurfaceGrid& g, double level,
             Rgb color, double width, double opacity) {
  const std::size_t nx = g.xs.size();
  const auto at = [&](std::size_t i, std::size_t j) { return g.z[j * nx + i]; };
  const auto cross = [&](double xa, double ya, double za, double xb, double yb, double zb) {
    const double t = (level - za) / (zb - za);
    return Vertex{frame.px(xa + (xb - xa) * t), frame.py(ya + (yb - ya) * t)};
  };
  for (std::size_t j = 0; j + 1 < g.ys.size(); ++j) {
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      const double x0 = g.xs[i], x1 = g.xs[i + 1], y0 = g.ys[j], y1 = g.ys[j + 1];
      const double a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      std::vector<Vertex> hits;
      if ((a < level) != (b < level)) hits.push_back(cross(x0, y0, a, x1, y0, b));
      if ((b < level) != (c < level)) hits.push_back(cross(x1, y0, b, x1, y1, c));
      if ((c < level) != (d < level)) hits.push_back(cross(x1, y1, c, x0, y1, d));
      if ((d < level) != (a < level)) hits.push_back(cross(x0, y1, d, x0, y0, a));
      if (hits.size() == 2) {
        canvas.polyline(hits, color, width, opacity);
      } else if (hits.size() == 4) {  // saddle: pair by the centre value
        const bool centre_above = (a + b + c + d) / 4 >= level;
        const bool a_above = a >= level;
        if (centre_above == a_above) {
          canvas.polyline({hits[0], hits[1]}, color, width, opacity);
          canvas.polyline({hits[2], hits[3]}, color, width, opacity);
        } else {
          canvas.polyline({hits[0], hits[3]}, color, width, opacity);
          canvas.polyline({hits[1], hits[2]}, color, width, opacity);
        }
      }
    }
  }
}

}  // namespace

SurfaceGrid compute_surface(const fuzzy::System& s, const SurfaceSpec& spec) {
  if (spec.grid < 2) throw std::invalid_argument("grid must be at least 2");
  const auto& xin = s.inputs[static_cast<std::size_t>(spec.x_input)];
  const auto& yin = s.inputs[static_cast<std::size_t>(spec.y_input)];
  SurfaceGrid g;
  g.xs =
      linspace(static_cast<double>(xin.range.min), static_cast<double>(xin.range.max), spec.grid);
  g.ys =
      linspace(static_cast<double>(yin.range.min), static_cast<double>(yin.range.max), spec.grid);
  g.z.reserve(g.xs.size() * g.ys.size());
  fuzzy::Workspace ws;
  std::vector<fuzzy::Scalar> in(s.input_count);
  std::vector<fuzzy::Scalar> out(s.output_count);
  for (std::size_t i = 0; i < s.input_count; ++i) {
    in[i] = static_cast<fuzzy::Scalar>(spec.held[i]);
  }
  const auto o = static_cast<std::size_t>(spec.output);
  for (double y : g.ys) {
    for (double x : g.xs) {
      in[static_cast<std::size_t>(spec.x_input)] = static_cast<fuzzy::Scalar>(x);
      in[static_cast<std::size_t>(spec.y_input)] = static_cast<fuzzy::Scalar>(y);
      fuzzy::reset(s, ws);
      if (fuzzy::evaluate(s, ws, in, out) != fuzzy::EvalStatus::kOk) {
        throw std::runtime_error("evaluation refused a grid point");
      }
      g.z.push_back(static_cast<double>(out[o]));
      std::string flags;
      for (std::size_t i = 0; i < s.input_count; ++i) {
        if (ws.report().input_flags[i] & fuzzy::kInputClamped) {
          add_flag(flags, "clamped", s.inputs[i].name.view());
        }
      }
      if (ws.report().output_flags[o] & fuzzy::kOutputNoRuleFired) {
        add_flag(flags, "no-rule-fired", s.outputs[o].name.view());
        ++g.no_rule_fired;
      }
      if (ws.report().output_flags[o] & fuzzy::kOutputZeroArea) {
        add_flag(flags, "zero-area", s.outputs[o].name.view());
        ++g.zero_area;
      }
      g.flags.push_back(std::move(flags));
    }
  }
  return g;
}

void draw_surface(Canvas& canvas, const fuzzy::System& s, const SurfaceSpec& spec,
                  const SurfaceGrid& g, const SurfaceText& text) {
  const auto& out = s.outputs[static_cast<std::size_t>(spec.output)];
  const double z_lo = static_cast<double>(out.range.min);
  const double z_hi = static_cast<double>(out.range.max);
  FrameSpec fs;
  fs.title = text.title;
  fs.subtitle = text.subtitle;
  fs.footer = text.footer;
  fs.x_label = text.x_label;
  fs.y_label = text.y_label;
  fs.x_min = g.xs.front();
  fs.x_max = g.xs.back();
  fs.y_min = g.ys.front();
  fs.y_max = g.ys.back();
  fs.right_margin = 150;
  const FigureFrame frame(canvas, fs);
  frame.draw_background(canvas);

  std::vector<double> t(g.z.size());
  for (std::size_t k = 0; k < g.z.size(); ++k) t[k] = (g.z[k] - z_lo) / (z_hi - z_lo);
  canvas.heat_map(frame.left(), frame.top(), frame.right() - frame.left(),
                  frame.bottom() - frame.top(), g.xs.size(), g.ys.size(), t);
  const auto z_ticks = nice_ticks(z_lo, z_hi, 7);
  for (double level : z_ticks) {
    if (level <= z_lo || level >= z_hi) continue;
    contour(canvas, frame, g, level, {255, 255, 255}, 1.1 * frame.scale(), 0.55);
  }
  frame.draw_axes(canvas);

  // Colour bar.
  const double bar_left = frame.right() + 28 * frame.scale();
  const double bar_width = 20 * frame.scale();
  const double bar_top = frame.top();
  const double bar_bottom = frame.bottom();
  constexpr int kSlices = 128;
  for (int k = 0; k < kSlices; ++k) {
    const double y0 = bar_bottom - (bar_bottom - bar_top) * (k + 1) / kSlices;
    const double h = (bar_bottom - bar_top) / kSlices;
    canvas.fill_rect(bar_left, y0, bar_width, h + 0.4, viridis((k + 0.5) / kSlices));
  }
  canvas.polyline({{bar_left, bar_top},
                   {bar_left + bar_width, bar_top},
                   {bar_left + bar_width, bar_bottom},
                   {bar_left, bar_bottom},
                   {bar_left, bar_top}},
                  kInk, 1.2 * frame.scale());
  const double step = z_ticks.size() >= 2 ? z_ticks[1] - z_ticks[0] : 1;
  double widest = 0;
  for (double tick : z_ticks) {
    const double y = bar_bottom - (tick - z_lo) / (z_hi - z_lo) * (bar_bottom - bar_top);
    canvas.line(bar_left + bar_width, y, bar_left + bar_width + 5 * frame.scale(), y, kInk,
                1.2 * frame.scale());
    const std::string label = tick_label(tick, step);
    widest = std::max(widest, canvas.text_width(label, frame.tick_font()));
    canvas.text(bar_left + bar_width + 9 * frame.scale(), y + frame.tick_font() * 0.36, label,
                {frame.tick_font(), Anchor::kStart, kInk});
  }
  canvas.text(bar_left + bar_width + 9 * frame.scale() + widest + 10 * frame.scale() +
                  frame.label_font() * 0.8,
              (bar_top + bar_bottom) / 2, text.z_label,
              {frame.label_font(), Anchor::kMiddle, kInk, false, /*vertical=*/true});
}

void write_surface_csv(std::ostream& os, const fuzzy::System& s, const SurfaceSpec& spec,
                       const SurfaceGrid& g) {
  CsvWriter w(os);
  w.row({name_of(s.inputs[static_cast<std::size_t>(spec.x_input)].name),
         name_of(s.inputs[static_cast<std::size_t>(spec.y_input)].name),
         name_of(s.outputs[static_cast<std::size_t>(spec.output)].name), "flags"});
  for (std::size_t j = 0; j < g.ys.size(); ++j) {
    for (std::size_t i = 0; i < g.xs.size(); ++i) {
      const std::size_t k = j * g.xs.size() + i;
      w.field(g.xs[i]).field(g.ys[j]).field(g.z[k]).field(g.flags[k]);
      w.end_row();
    }
  }
}

}  // namespace stiffis::cli::plot
