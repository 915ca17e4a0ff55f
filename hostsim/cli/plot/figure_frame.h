#pragma once
// The common frame of every figure: title, subtitle, a plot area with ticked and labelled axes.
// Maps data coordinates to pixels. Sizes scale with the figure height (675 px = 1).

#include <string>

#include "canvas.h"

namespace stiffis::cli::plot {

/// What the frame shows.
struct FrameSpec {
  std::string title;            ///< bold, top centre
  std::string subtitle;         ///< grey, under the title (shrunk to fit the width)
  std::string footer;           ///< small print, bottom right (source file, grid)
  std::string x_label;          ///< under the x axis, e.g. "stiffness (N/mm)"
  std::string y_label;          ///< left of the y axis, rotated
  double x_min = 0, x_max = 1;  ///< x data range (left to right)
  double y_min = 0, y_max = 1;  ///< y data range (bottom to top)
  double y_tick_max = 1e300;    ///< no y tick label above this (MF plots stop at 1)
  double right_margin = 40;     ///< pixels (at scale 1) right of the plot area (colour bar room)
  bool y_grid = false;          ///< light horizontal grid lines at the y ticks
};

/// Layout of a drawn frame: the plot area and the data -> pixel mapping.
class FigureFrame {
 public:
  /// Computes the layout for `canvas` (does not draw).
  FigureFrame(const Canvas& canvas, FrameSpec spec);
  /// Title, subtitle, grid lines (if asked); call before the data.
  void draw_background(Canvas& canvas) const;
  /// Plot-area border, ticks, tick labels and axis labels; call after the data.
  void draw_axes(Canvas& canvas) const;

  [[nodiscard]] double px(double x) const;                 ///< data x -> pixel x
  [[nodiscard]] double py(double y) const;                 ///< data y -> pixel y
  [[nodiscard]] double left() const { return left_; }      ///< plot area, pixels
  [[nodiscard]] double right() const { return right_; }    ///< plot area, pixels
  [[nodiscard]] double top() const { return top_; }        ///< plot area, pixels
  [[nodiscard]] double bottom() const { return bottom_; }  ///< plot area, pixels
  [[nodiscard]] double scale() const { return scale_; }    ///< figure height / 675
  /// Font sizes used by the frame, for matching text in the figures.
  [[nodiscard]] double tick_font() const { return 13 * scale_; }
  [[nodiscard]] double label_font() const { return 15 * scale_; }

 private:
  FrameSpec spec_;
  double scale_ = 1;
  double left_ = 0, right_ = 0, top_ = 0, bottom_ = 0;
};

/// Colours shared by the figures.
inline constexpr Rgb kInk{0x22, 0x22, 0x22};    ///< text and axes
inline constexpr Rgb kMuted{0x66, 0x66, 0x66};  ///< subtitles
inline constexpr Rgb kGrid{0xdd, 0xdd, 0xdd};   ///< grid lines

}  // namespace stiffis::cli::plot
