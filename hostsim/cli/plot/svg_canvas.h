#pragma once
// A Canvas that records SVG 1.1 (hand-written, no dependencies). Text is real SVG text in a
// sans-serif font, so the file stays small and searchable.

#include <string>

#include "canvas.h"

namespace stiffis::cli::plot {

class SvgCanvas final : public Canvas {
 public:
  /// A white figure of `width` x `height` pixels.
  SvgCanvas(double width, double height);
  [[nodiscard]] double width() const override { return width_; }
  [[nodiscard]] double height() const override { return height_; }
  void fill_rect(double x, double y, double w, double h, Rgb fill, double opacity) override;
  void polyline(const std::vector<Vertex>& points, Rgb stroke, double width_px, double opacity,
                bool dashed) override;
  void text(double x, double y, std::string_view s, const TextStyle& style) override;
  void heat_map(double left, double top, double w, double h, std::size_t nx, std::size_t ny,
                const std::vector<double>& t) override;
  [[nodiscard]] double text_width(std::string_view s, double size_px) const override;
  /// The finished document.
  [[nodiscard]] std::string document() const;

 private:
  double width_;
  double height_;
  std::string body_;
};

/// `s` with &, <, >, " escaped for XML text and attributes.
[[nodiscard]] std::string xml_escape(std::string_view s);

}  // namespace stiffis::cli::plot
