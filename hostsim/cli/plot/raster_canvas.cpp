#include "raster_canvas.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "colormap.h"
#include "raster_font.h"

namespace stiffis::cli::plot {

int font_pixel(double size_px) {
  return std::max(1, static_cast<int>(std::lround(size_px / 7.5)));
}

RasterCanvas::RasterCanvas(int width, int height)
    : width_(std::max(width, 1)),
      height_(std::max(height, 1)),
      rgb_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3, 255) {}

Rgb RasterCanvas::pixel(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                         static_cast<std::size_t>(x)) *
                        3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void RasterCanvas::blend(int x, int y, Rgb c, double alpha) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_ || alpha <= 0) return;
  alpha = std::min(alpha, 1.0);
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                         static_cast<std::size_t>(x)) *
                        3;
  const auto mix = [alpha](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + (over - under) * alpha));
  };
  rgb_[i] = mix(rgb_[i], c.r);
  rgb_[i + 1] = mix(rgb_[i + 1], c.g);
  rgb_[i + 2] = mix(rgb_[i + 2], c.b);
}

void RasterCanvas::fill_rect(double x, double y, double w, double h, Rgb fill, double opacity) {
  // A pixel belongs to the rectangle when its centre does: adjacent cells tile without seams.
  const int x0 = static_cast<int>(std::ceil(x - 0.5));
  const int x1 = static_cast<int>(std::ceil(x + w - 0.5));
  const int y0 = static_cast<int>(std::ceil(y - 0.5));
  const int y1 = static_cast<int>(std::ceil(y + h - 0.5));
  for (int py = std::max(y0, 0); py < std::min(y1, height_); ++py) {
    for (int px = std::max(x0, 0); px < std::min(x1, width_); ++px) blend(px, py, fill, opacity);
  }
}

void RasterCanvas::segment(double x0, double y0, double x1, double y1, Rgb c, double half_width,
                           double opacity) {
  // Coverage from the distance of each pixel centre to the segment (a cheap, even antialiasing).
  const double reach = half_width + 1.0;
  const int bx0 = static_cast<int>(std::floor(std::min(x0, x1) - reach));
  const int bx1 = static_cast<int>(std::ceil(std::max(x0, x1) + reach));
  const int by0 = static_cast<int>(std::floor(std::min(y0, y1) - reach));
  const int by1 = static_cast<int>(std::ceil(std::max(y0, y1) + reach));
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double len2 = dx * dx + dy * dy;
  for (int py = std::max(by0, 0); py <= std::min(by1, height_ - 1); ++py) {
    for (int px = std::max(bx0, 0); px <= std::min(bx1, width_ - 1); ++px) {
      const double cx = px + 0.5;
      const double cy = py + 0.5;
      double t = len2 > 0 ? ((cx - x0) * dx + (cy - y0) * dy) / len2 : 0;
      t = std::clamp(t, 0.0, 1.0);
      const double d = std::hypot(cx - (x0 + t * dx), cy - (y0 + t * dy));
      const double coverage = std::clamp(half_width + 0.5 - d, 0.0, 1.0);
      if (coverage > 0) {
        // Blend towards the stroke only as far as this segment covers more than already drawn.
        blend(px, py, c, coverage * opacity);
      }
    }
  }
}

void RasterCanvas::polyline(const std::vector<Vertex>& points, Rgb stroke, double width_px,
                            double opacity, bool dashed) {
  const double half = std::max(width_px, 0.5) / 2;
  double phase = 0;  // distance along the dash pattern (6 on, 4 off)
  for (std::size_t i = 1; i < points.size(); ++i) {
    const auto [x0, y0] = points[i - 1];
    const auto [x1, y1] = points[i];
    if (!dashed) {
      segment(x0, y0, x1, y1, stroke, half, opacity);
      continue;
    }
    const double len = std::hypot(x1 - x0, y1 - y0);
    double s = 0;
    while (s < len) {
      const double in_pattern = std::fmod(phase, 10.0);
      const double run = std::min(len - s, (in_pattern < 6 ? 6 : 10) - in_pattern);
      if (in_pattern < 6) {
        const double a = s / len;
        const double b = (s + run) / len;
        segment(x0 + (x1 - x0) * a, y0 + (y1 - y0) * a, x0 + (x1 - x0) * b, y0 + (y1 - y0) * b,
                stroke, half, opacity);
      }
      s += run;
      phase += run;
    }
  }
}

void RasterCanvas::heat_map(double left, double top, double w, double h, std::size_t nx,
                            std::size_t ny, const std::vector<double>& t) {
  if (nx < 2 || ny < 2 || t.size() < nx * ny) return;
  const int x0 = std::max(0, static_cast<int>(std::ceil(left - 0.5)));
  const int x1 = std::min(width_, static_cast<int>(std::ceil(left + w - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(top - 0.5)));
  const int y1 = std::min(height_, static_cast<int>(std::ceil(top + h - 0.5)));
  const double last_i = static_cast<double>(nx - 1);
  const double last_j = static_cast<double>(ny - 1);
  for (int py = y0; py < y1; ++py) {
    const double v = std::clamp((top + h - (py + 0.5)) / h, 0.0, 1.0) * last_j;
    const auto j = std::min(static_cast<std::size_t>(v), ny - 2);
    const double fv = v - static_cast<double>(j);
    for (int px = x0; px < x1; ++px) {
      const double u = std::clamp((px + 0.5 - left) / w, 0.0, 1.0) * last_i;
      const auto i = std::min(static_cast<std::size_t>(u), nx - 2);
      const double fu = u - static_cast<double>(i);
      const double bottom_row = t[j * nx + i] * (1 - fu) + t[j * nx + i + 1] * fu;
      const double top_row = t[(j + 1) * nx + i] * (1 - fu) + t[(j + 1) * nx + i + 1] * fu;
      blend(px, py, viridis(bottom_row * (1 - fv) + top_row * fv), 1);
    }
  }
}

double RasterCanvas::text_width(std::string_view s, double size_px) const {
  const int k = font_pixel(size_px);
  return s.empty() ? 0 : static_cast<double>(k * (kGlyphAdvance * static_cast<int>(s.size()) - 1));
}

void RasterCanvas::text(double x, double y, std::string_view s, const TextStyle& style) {
  const int k = font_pixel(style.size_px);
  const double w = text_width(s, style.size_px);
  const double shift = style.anchor == Anchor::kStart    ? 0
                       : style.anchor == Anchor::kMiddle ? w / 2
                                                         : w;
  const int bold_passes = style.bold ? 2 : 1;
  const int base_x = static_cast<int>(std::lround(x));
  const int base_y = static_cast<int>(std::lround(y));
  const int start = static_cast<int>(std::lround(shift));
  for (std::size_t n = 0; n < s.size(); ++n) {
    const auto& rows = glyph(s[n]);
    for (int r = 0; r < kGlyphRows; ++r) {
      for (int c = 0; c < kGlyphColumns; ++c) {
        if (!(rows[static_cast<std::size_t>(r)] & (1u << (kGlyphColumns - 1 - c)))) continue;
        for (int pass = 0; pass < bold_passes; ++pass) {
          // u along the text, v across it (0 at the top of a capital, baseline at kGlyphAscent).
          const int u = (static_cast<int>(n) * kGlyphAdvance + c) * k + pass * std::max(1, k / 2);
          const int v = (r - kGlyphAscent) * k;
          for (int a = 0; a < k; ++a) {
            for (int b = 0; b < k; ++b) {
              if (style.vertical) {
                blend(base_x + v + b, base_y + start - u - a - 1, style.color, 1);
              } else {
                blend(base_x - start + u + a, base_y + v + b, style.color, 1);
              }
            }
          }
        }
      }
    }
  }
}

std::string RasterCanvas::png_data() const {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width_);
  image.height = static_cast<png_uint_32>(height_);
  image.format = PNG_FORMAT_RGB;
  const auto fail = [&image]() {
    const std::string message = image.message;
    png_image_free(&image);
    throw std::runtime_error("cannot encode PNG: " + message);
  };
  // First pass with no buffer asks libpng for the encoded size.
  png_alloc_size_t size = 0;
  if (png_image_write_to_memory(&image, nullptr, &size, 0, rgb_.data(), width_ * 3, nullptr) == 0) {
    fail();
  }
  std::string bytes(size, '\0');
  if (png_image_write_to_memory(&image, bytes.data(), &size, 0, rgb_.data(), width_ * 3, nullptr) ==
      0) {
    fail();
  }
  bytes.resize(size);
  return bytes;
}

}  // namespace stiffis::cli::plot
