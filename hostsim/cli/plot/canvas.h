#pragma once
// The drawing surface the figures are laid out on, in pixels (origin top left, y down). Two
// backends draw the same figure: SvgCanvas (vector text) and RasterCanvas (PNG via libpng, with a
// built-in bitmap font), so an SVG and a PNG of one plot look alike.

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace stiffis::cli::plot {

/// An opaque sRGB colour.
struct Rgb {
  std::uint8_t r = 0;  ///< red 0..255
  std::uint8_t g = 0;  ///< green 0..255
  std::uint8_t b = 0;  ///< blue 0..255
};

/// Horizontal placement of text relative to its anchor point.
enum class Anchor : std::uint8_t { kStart, kMiddle, kEnd };

/// Text style.
struct TextStyle {
  double size_px = 12;             ///< cap-to-descender height, roughly
  Anchor anchor = Anchor::kStart;  ///< x placement
  Rgb color{};                     ///< fill
  bool bold = false;               ///< heavier weight (titles)
  bool vertical = false;           ///< rotated 90 degrees counter-clockwise (y-axis labels)
};

/// A vertex of a polyline, in pixels.
using Vertex = std::pair<double, double>;

/// Drawing operations of the figures.
class Canvas {
 public:
  virtual ~Canvas() = default;
  /// Figure size in pixels.
  [[nodiscard]] virtual double width() const = 0;
  [[nodiscard]] virtual double height() const = 0;
  /// Filled axis-aligned rectangle; `opacity` in [0, 1].
  virtual void fill_rect(double x, double y, double w, double h, Rgb fill, double opacity = 1) = 0;
  /// Open polyline of the given stroke width; dashed draws 6 px on, 4 px off.
  virtual void polyline(const std::vector<Vertex>& points, Rgb stroke, double width_px,
                        double opacity = 1, bool dashed = false) = 0;
  /// One line of text whose baseline passes through (x, y) (for vertical text: x is the
  /// baseline, y the anchor).
  virtual void text(double x, double y, std::string_view s, const TextStyle& style) = 0;
  /// A colour-mapped field over the rectangle (left, top, w, h): `t` holds nx * ny values in
  /// [0, 1] at evenly spaced nodes, row-major from the bottom row up (node (0, 0) at the bottom
  /// left corner, node (nx-1, ny-1) at the top right). Raster backends interpolate bilinearly
  /// per pixel; vector backends draw one cell around each node.
  virtual void heat_map(double left, double top, double w, double h, std::size_t nx, std::size_t ny,
                        const std::vector<double>& t) = 0;
  /// Estimated advance width of `s` at `size_px` (for layout; both backends honour it roughly).
  [[nodiscard]] virtual double text_width(std::string_view s, double size_px) const = 0;

  /// Convenience: a straight segment.
  void line(double x0, double y0, double x1, double y1, Rgb stroke, double width_px,
            double opacity = 1) {
    polyline({{x0, y0}, {x1, y1}}, stroke, width_px, opacity);
  }
};

}  // namespace stiffis::cli::plot
