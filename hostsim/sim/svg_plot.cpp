#include "sim/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cli/plot/svg_canvas.h"
#include "hostio/replace_file.h"

namespace stiffis::hostsim {
namespace {

namespace plot = cli::plot;

constexpr double kWidth = 960.0;
constexpr double kPanelHeight = 220.0;
constexpr double kLeft = 80.0;
constexpr double kRight = 20.0;
constexpr double kTop = 40.0;
constexpr double kGap = 40.0;
constexpr double kFontPx = 12.0;

constexpr plot::Rgb kBlack{0, 0, 0};
constexpr plot::Rgb kFrame{0x88, 0x88, 0x88};
constexpr plot::Rgb kGrid{0xee, 0xee, 0xee};
constexpr plot::Rgb kMarker{0xcc, 0x66, 0x66};
constexpr plot::Rgb kSeries{0x1f, 0x5f, 0xa8};

std::string formatted(const char* format, double value) {
  char text[32];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string svg_plot_document(const std::string& title, const std::vector<double>& x_s,
                              const std::vector<PlotSeries>& series,
                              const std::vector<PlotMarker>& markers) {
  const double height = kTop + static_cast<double>(series.size()) * (kPanelHeight + kGap);
  const double x_min = x_s.empty() ? 0.0 : x_s.front();
  double x_max = x_s.empty() ? 1.0 : x_s.back();
  if (x_max <= x_min) x_max = x_min + 1.0;
  const double plot_width = kWidth - kLeft - kRight;
  const auto px = [&](double x) { return kLeft + (x - x_min) / (x_max - x_min) * plot_width; };

  plot::SvgCanvas svg(kWidth, height);
  plot::Canvas& canvas = svg;  // the defaults of the drawing calls are the interface's
  const plot::TextStyle label{kFontPx, plot::Anchor::kStart, kBlack};
  canvas.text(kLeft, 22, title, {15, plot::Anchor::kStart, kBlack});
  for (std::size_t p = 0; p < series.size(); ++p) {
    const PlotSeries& s = series[p];
    const double top = kTop + static_cast<double>(p) * (kPanelHeight + kGap);
    double y_min = std::numeric_limits<double>::infinity();
    double y_max = -std::numeric_limits<double>::infinity();
    for (const double y : s.y) {
      if (std::isfinite(y)) {
        y_min = std::min(y_min, y);
        y_max = std::max(y_max, y);
      }
    }
    if (!std::isfinite(y_min)) y_min = 0.0, y_max = 1.0;
    const double pad =
        y_max > y_min ? 0.05 * (y_max - y_min) : std::max(1e-9, 0.05 * std::fabs(y_max));
    y_min -= pad;
    y_max += pad;
    const auto py = [&](double y) {
      return top + kPanelHeight - (y - y_min) / (y_max - y_min) * kPanelHeight;
    };
    canvas.polyline({{kLeft, top},
                     {kLeft + plot_width, top},
                     {kLeft + plot_width, top + kPanelHeight},
                     {kLeft, top + kPanelHeight},
                     {kLeft, top}},
                    kFrame, 1);
    canvas.text(kLeft, top - 6.0, s.title + " (" + s.unit + ")", label);
    for (int tick = 0; tick <= 4; ++tick) {
      const double y = y_min + (y_max - y_min) * tick / 4.0;
      canvas.text(kLeft - 6.0, py(y) + 4.0, formatted("%.4g", y),
                  {kFontPx, plot::Anchor::kEnd, kBlack});
      canvas.line(kLeft, py(y), kLeft + plot_width, py(y), kGrid, 1);
    }
    for (const auto& m : markers) {
      canvas.polyline({{px(m.x_s), top}, {px(m.x_s), top + kPanelHeight}}, kMarker, 1, 1,
                      /*dashed=*/true);
      if (p == 0) {
        canvas.text(px(m.x_s) + 3.0, top + 14.0, m.label, {kFontPx, plot::Anchor::kStart, kMarker});
      }
    }
    // One polyline per run of finite values, so unanswered samples show as gaps.
    std::vector<plot::Vertex> run;
    const std::size_t n = std::min(x_s.size(), s.y.size());
    for (std::size_t i = 0; i <= n; ++i) {
      if (i < n && std::isfinite(s.y[i])) {
        run.emplace_back(px(x_s[i]), py(s.y[i]));
        continue;
      }
      // A lone sample is a run too: drawn as a dot-long segment so that it shows.
      if (run.size() == 1) run.push_back(run.front());
      canvas.polyline(run, kSeries, 1);
      run.clear();
    }
  }
  const double bottom = kTop + static_cast<double>(series.size()) * (kPanelHeight + kGap) - kGap;
  for (int tick = 0; tick <= 8; ++tick) {
    const double x = x_min + (x_max - x_min) * tick / 8.0;
    canvas.text(px(x), bottom + 16.0, formatted("%.2f s", x),
                {kFontPx, plot::Anchor::kMiddle, kBlack});
  }
  return svg.document();
}

void write_svg_plot(std::FILE* out, const std::string& title, const std::vector<double>& x_s,
                    const std::vector<PlotSeries>& series, const std::vector<PlotMarker>& markers) {
  const std::string document = svg_plot_document(title, x_s, series, markers);
  std::fwrite(document.data(), 1, document.size(), out);
}

bool write_svg_plot(const std::string& path, const std::string& title,
                    const std::vector<double>& x_s, const std::vector<PlotSeries>& series,
                    const std::vector<PlotMarker>& markers, std::string& error) {
  hostio::ReplacementFile out;
  if (!out.open(path, error)) {
    error = path + ": cannot write: " + error;
    return false;
  }
  write_svg_plot(out.stream(), title, x_s, series, markers);
  if (!out.commit(error)) {
    error = path + ": cannot write: " + error;
    return false;
  }
  return true;
}

}  // namespace stiffis::hostsim
