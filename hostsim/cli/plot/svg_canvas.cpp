#include "svg_canvas.h"

#include <cstdio>

#include "colormap.h"

namespace stiffis::cli::plot {

namespace {

std::string hex(Rgb c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// Appends every part (append() only: GCC 12 reports a false -Wrestrict on `"x" + string`).
template <typename... Parts>
void cat(std::string& out, const Parts&... parts) {
  (out.append(std::string_view(parts)), ...);
}

}  // namespace

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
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

SvgCanvas::SvgCanvas(double width, double height) : width_(width), height_(height) {
  fill_rect(0, 0, width, height, {255, 255, 255}, 1);
}

void SvgCanvas::fill_rect(double x, double y, double w, double h, Rgb fill, double opacity) {
  cat(body_, "<rect x=\"", num(x), "\" y=\"", num(y), "\" width=\"", num(w), "\" height=\"", num(h),
      "\" fill=\"", hex(fill), "\"");
  if (opacity < 1) cat(body_, " fill-opacity=\"", num(opacity), "\"");
  body_.append("/>\n");
}

void SvgCanvas::polyline(const std::vector<Vertex>& points, Rgb stroke, double width_px,
                         double opacity, bool dashed) {
  if (points.size() < 2) return;
  cat(body_, "<polyline fill=\"none\" stroke=\"", hex(stroke), "\" stroke-width=\"", num(width_px),
      "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"");
  if (opacity < 1) cat(body_, " stroke-opacity=\"", num(opacity), "\"");
  if (dashed) body_.append(" stroke-dasharray=\"6 4\"");
  body_.append(" points=\"");
  for (std::size_t i = 0; i < points.size(); ++i) {
    cat(body_, i ? " " : "", num(points[i].first), ",", num(points[i].second));
  }
  body_.append("\"/>\n");
}

void SvgCanvas::text(double x, double y, std::string_view s, const TextStyle& style) {
  const char* anchor = style.anchor == Anchor::kStart    ? "start"
                       : style.anchor == Anchor::kMiddle ? "middle"
                                                         : "end";
  cat(body_, "<text x=\"", num(x), "\" y=\"", num(y), "\" font-size=\"", num(style.size_px),
      "\" text-anchor=\"", anchor, "\" fill=\"", hex(style.color), "\"");
  if (style.bold) body_.append(" font-weight=\"bold\"");
  if (style.vertical) cat(body_, " transform=\"rotate(-90 ", num(x), " ", num(y), ")\"");
  cat(body_, ">", xml_escape(s), "</text>\n");
}

double SvgCanvas::text_width(std::string_view s, double size_px) const {
  return 0.56 * size_px * static_cast<double>(s.size());  // average sans-serif advance
}

void SvgCanvas::heat_map(double left, double top, double w, double h, std::size_t nx,
                         std::size_t ny, const std::vector<double>& t) {
  // One cell per node, half cells along the edges; crisp edges so no seams show between cells.
  body_.append("<g shape-rendering=\"crispEdges\">\n");
  const auto edge = [](double extent, std::size_t n, std::size_t k) {  // boundary k - 1/2
    if (k == 0) return 0.0;
    if (k >= n) return extent;
    return extent * (static_cast<double>(k) - 0.5) / static_cast<double>(n - 1);
  };
  for (std::size_t j = 0; j < ny; ++j) {
    const double y_top = top + h - edge(h, ny, j + 1);
    const double y_bottom = top + h - edge(h, ny, j);
    for (std::size_t i = 0; i < nx; ++i) {
      const double x0 = left + edge(w, nx, i);
      const double x1 = left + edge(w, nx, i + 1);
      fill_rect(x0, y_top, x1 - x0 + 0.3, y_bottom - y_top + 0.3, viridis(t[j * nx + i]), 1);
    }
  }
  body_.append("</g>\n");
}

std::string SvgCanvas::document() const {
  std::string doc;
  cat(doc, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n",
      "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"", num(width_),
      "\" height=\"", num(height_), "\" viewBox=\"0 0 ", num(width_), " ", num(height_),
      "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n", body_, "</svg>\n");
  return doc;
}

}  // namespace stiffis::cli::plot
