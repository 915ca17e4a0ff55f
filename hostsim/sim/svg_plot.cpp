#include "sim/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "hostio/replace_file.h"

namespace stiffis::hostsim {
namespace {

constexpr double kWidth = 960.0;
constexpr double kPanelHeight = 220.0;
constexpr double kLeft = 80.0;
constexpr double kRight = 20.0;
constexpr double kTop = 40.0;
constexpr double kGap = 40.0;

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

void write_svg_plot(std::FILE* out, const std::string& title, const std::vector<double>& x_s,
                    const std::vector<PlotSeries>& series, const std::vector<PlotMarker>& markers) {
  const double height = kTop + static_cast<double>(series.size()) * (kPanelHeight + kGap);
  const double x_min = x_s.empty() ? 0.0 : x_s.front();
  double x_max = x_s.empty() ? 1.0 : x_s.back();
  if (x_max <= x_min) x_max = x_min + 1.0;
  const double plot_width = kWidth - kLeft - kRight;
  const auto px = [&](double x) { return kLeft + (x - x_min) / (x_max - x_min) * plot_width; };

  std::fprintf(out,
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" "
               "font-family=\"sans-serif\" font-size=\"12\">\n"
               "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n"
               "<text x=\"%.0f\" y=\"22\" font-size=\"15\">%s</text>\n",
               kWidth, height, kLeft, escape(title).c_str());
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
    std::fprintf(out,
                 "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"none\" "
                 "stroke=\"#888\"/>\n<text x=\"%.1f\" y=\"%.1f\">%s (%s)</text>\n",
                 kLeft, top, plot_width, kPanelHeight, kLeft, top - 6.0, escape(s.title).c_str(),
                 escape(s.unit).c_str());
    for (int tick = 0; tick <= 4; ++tick) {
      const double y = y_min + (y_max - y_min) * tick / 4.0;
      std::fprintf(out,
                   "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"end\">%.4g</text>"
                   "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#eee\"/>\n",
                   kLeft - 6.0, py(y) + 4.0, y, kLeft, kLeft + plot_width, py(y), py(y));
    }
    for (const auto& m : markers) {
      std::fprintf(out,
                   "<line x1=\"%.1f\" x2=\"%.1f\" y1=\"%.1f\" y2=\"%.1f\" stroke=\"#c66\" "
                   "stroke-dasharray=\"4 3\"/>\n",
                   px(m.x_s), px(m.x_s), top, top + kPanelHeight);
      if (p == 0) {
        std::fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" fill=\"#c66\">%s</text>\n", px(m.x_s) + 3.0,
                     top + 14.0, escape(m.label).c_str());
      }
    }
    // One polyline per run of finite values, so unanswered samples show as gaps.
    bool open = false;
    const std::size_t n = std::min(x_s.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.y[i])) {
        if (open) std::fprintf(out, "\"/>\n");
        open = false;
        continue;
      }
      if (!open) std::fprintf(out, "<polyline fill=\"none\" stroke=\"#1f5fa8\" points=\"");
      open = true;
      std::fprintf(out, "%.1f,%.1f ", px(x_s[i]), py(s.y[i]));
    }
    if (open) std::fprintf(out, "\"/>\n");
  }
  const double bottom = kTop + static_cast<double>(series.size()) * (kPanelHeight + kGap) - kGap;
  for (int tick = 0; tick <= 8; ++tick) {
    const double x = x_min + (x_max - x_min) * tick / 8.0;
    std::fprintf(out, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"middle\">%.2f s</text>\n", px(x),
                 bottom + 16.0, x);
  }
  std::fprintf(out, "</svg>\n");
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
