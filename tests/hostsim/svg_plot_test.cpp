#include "sim/svg_plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace stiffis::hostsim {
namespace {

TEST(SvgPlot, WritesOnePanelPerSeriesWithGapsForMissingSamples) {
  const std::string path = std::string(STIFFIS_BINARY_DIR) + "/plot_test.svg";
  std::vector<double> x{0.0, 0.1, 0.2, 0.3, 0.4};
  std::vector<PlotSeries> series{
      {"stability", "1", {1, 2, std::numeric_limits<double>::quiet_NaN(), 4, 5}},
      {"stiffness", "N/mm", {900, 950, 1000, 1100, 1200}}};
  std::string error;
  ASSERT_TRUE(write_svg_plot(path, "run <1>", x, series, {{0.2, "posture 2"}}, error)) << error;
  std::stringstream text;
  text << std::ifstream(path).rdbuf();
  const std::string svg = text.str();
  // The canvas's document: an XML declaration, then the <svg> root (it was the root alone).
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(svg.find("<svg"), svg.find('\n') + 1);
  EXPECT_NE(svg.find("run &lt;1&gt;"), std::string::npos);
  EXPECT_NE(svg.find("stiffness (N/mm)"), std::string::npos);
  EXPECT_NE(svg.find("posture 2"), std::string::npos);
  std::size_t polylines = 0;
  // Data lines only: the canvas draws frames, grid and markers as polylines too.
  const std::string data_line = "<polyline fill=\"none\" stroke=\"#1f5fa8\"";
  for (std::size_t at = svg.find(data_line); at != std::string::npos;
       at = svg.find(data_line, at + 1))
    ++polylines;
  EXPECT_EQ(polylines, 3u);  // the NaN splits the stability line in two
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SvgPlot, ReportsAnUnwritablePath) {
  std::string error;
  EXPECT_FALSE(write_svg_plot("/nonexistent-dir/x.svg", "t", {}, {}, {}, error));
  EXPECT_NE(error.find("/nonexistent-dir/x.svg: cannot write"), std::string::npos) << error;
}

// A figure is replaced whole, never written through a link to some other file.
TEST(SvgPlot, RefusesASymbolicLinkAndLeavesItsTarget) {
  const std::string dir = std::string(STIFFIS_BINARY_DIR) + "/svg_link_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/target.txt") << "keep"; }
  std::filesystem::create_symlink("target.txt", dir + "/plot.svg");
  std::string error;
  EXPECT_FALSE(write_svg_plot(dir + "/plot.svg", "t", {0.0}, {{"s", "1", {1.0}}}, {}, error));
  EXPECT_NE(error.find("symbolic link"), std::string::npos) << error;
  std::stringstream text;
  text << std::ifstream(dir + "/target.txt").rdbuf();
  EXPECT_EQ(text.str(), "keep");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 2);  // no temporary left
}

}  // namespace
}  // namespace stiffis::hostsim
