#pragma once
// The simulator's figure: stacked line panels sharing one time axis ("stability and stiffness
// over time"), drawn on the SVG canvas of `stiffis plot` (hostsim/cli/plot/svg_canvas.h), so
// that the project has one SVG writer. Host side.

#include <cstdio>
#include <string>
#include <vector>

namespace stiffis::hostsim {

/// One panel: a named series of y values over the shared x values.
struct PlotSeries {
  std::string title;      ///< e.g. "stability"
  std::string unit;       ///< e.g. "N/mm" (shown next to the title)
  std::vector<double> y;  ///< one per x; NaN leaves a gap (sample without an answer)
};

/// A vertical marker with its label (segment boundaries, e.g. posture changes).
struct PlotMarker {
  double x_s;         ///< where, s
  std::string label;  ///< e.g. "posture 3"
};

/// The SVG document of `series` as stacked panels over `x_s` (seconds), with `markers`.
[[nodiscard]] std::string svg_plot_document(const std::string& title,
                                            const std::vector<double>& x_s,
                                            const std::vector<PlotSeries>& series,
                                            const std::vector<PlotMarker>& markers);

/// svg_plot_document() written to `out` (the caller checks the stream).
void write_svg_plot(std::FILE* out, const std::string& title, const std::vector<double>& x_s,
                    const std::vector<PlotSeries>& series, const std::vector<PlotMarker>& markers);

/// The same into `path`, replaced atomically (hostio::ReplacementFile): a reader never sees a
/// half-written figure. False with `error` ("PATH: cannot write: reason") when it cannot be.
bool write_svg_plot(const std::string& path, const std::string& title,
                    const std::vector<double>& x_s, const std::vector<PlotSeries>& series,
                    const std::vector<PlotMarker>& markers, std::string& error);

}  // namespace stiffis::hostsim
