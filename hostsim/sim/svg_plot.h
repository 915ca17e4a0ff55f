#pragma once
// A dependency-free SVG line plot: stacked panels sharing one time axis (the simulator's
// "stability and stiffness over time"). Host side; writes the whole file at once.

#include <string>
#include <vector>

namespace stiffis::hostsim {

/// One panel: a named series of y values over the shared x values.
struct PlotSeries {
  std::string title;      ///< e.g. "stability"
  std::string unit;       ///< e.g. "N/mm" (shown next to the title)
  std::vector<double> y;  ///< one per x; NaN leaves a gap (sample without an answer)
};

/// Writes `series` as stacked panels over `x_s` (seconds) to `path`. Optional vertical markers
/// (segment boundaries, e.g. posture changes) are drawn with their labels. False and `error`
/// when the file cannot be written.
struct PlotMarker {
  double x_s;         ///< where, s
  std::string label;  ///< e.g. "posture 3"
};
bool write_svg_plot(const std::string& path, const std::string& title,
                    const std::vector<double>& x_s, const std::vector<PlotSeries>& series,
                    const std::vector<PlotMarker>& markers, std::string& error);

}  // namespace stiffis::hostsim
