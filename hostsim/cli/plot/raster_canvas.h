#pragma once
// A Canvas that rasterises into an RGB image (antialiased lines, the built-in bitmap font) and
// writes it as PNG with libpng.

#include <string>
#include <vector>

#include "canvas.h"

namespace stiffis::cli::plot {

class RasterCanvas final : public Canvas {
 public:
  /// A white image of `width` x `height` pixels (both >= 1).
  RasterCanvas(int width, int height);
  [[nodiscard]] double width() const override { return width_; }
  [[nodiscard]] double height() const override { return height_; }
  void fill_rect(double x, double y, double w, double h, Rgb fill, double opacity) override;
  void polyline(const std::vector<Vertex>& points, Rgb stroke, double width_px, double opacity,
                bool dashed) override;
  void text(double x, double y, std::string_view s, const TextStyle& style) override;
  void heat_map(double left, double top, double w, double h, std::size_t nx, std::size_t ny,
                const std::vector<double>& t) override;
  [[nodiscard]] double text_width(std::string_view s, double size_px) const override;

  /// The pixel at (x, y).
  [[nodiscard]] Rgb pixel(int x, int y) const;
  /// The image as the bytes of an 8-bit RGB PNG file (the caller writes them, atomically);
  /// throws std::runtime_error with libpng's message.
  [[nodiscard]] std::string png_data() const;

 private:
  void blend(int x, int y, Rgb c, double alpha);
  void segment(double x0, double y0, double x1, double y1, Rgb c, double half_width,
               double opacity);

  int width_;
  int height_;
  std::vector<std::uint8_t> rgb_;  // row-major, 3 bytes a pixel
};

/// Font pixel size the PNG backend uses for text of `size_px` (>= 1).
[[nodiscard]] int font_pixel(double size_px);

}  // namespace stiffis::cli::plot
