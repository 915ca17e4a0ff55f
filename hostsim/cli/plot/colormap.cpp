#include "colormap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace stiffis::cli::plot {

Rgb viridis(double t) {
  static constexpr std::array<Rgb, 11> kStops = {{{0x44, 0x01, 0x54},
                                                  {0x48, 0x24, 0x75},
                                                  {0x41, 0x44, 0x87},
                                                  {0x35, 0x5f, 0x8d},
                                                  {0x2a, 0x78, 0x8e},
                                                  {0x21, 0x91, 0x8c},
                                                  {0x22, 0xa8, 0x84},
                                                  {0x44, 0xbf, 0x70},
                                                  {0x7a, 0xd1, 0x51},
                                                  {0xbd, 0xdf, 0x26},
                                                  {0xfd, 0xe7, 0x25}}};
  if (!(t > 0)) t = 0;  // also maps NaN to the low end
  if (t > 1) t = 1;
  const double pos = t * static_cast<double>(kStops.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(pos), kStops.size() - 2);
  const double f = pos - static_cast<double>(i);
  const auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + (b - a) * f));
  };
  return {mix(kStops[i].r, kStops[i + 1].r), mix(kStops[i].g, kStops[i + 1].g),
          mix(kStops[i].b, kStops[i + 1].b)};
}

Rgb category_color(std::size_t i) {
  static constexpr std::array<Rgb, 10> kPalette = {{{0x1f, 0x77, 0xb4},
                                                    {0xd6, 0x27, 0x28},
                                                    {0x2c, 0xa0, 0x2c},
                                                    {0xff, 0x7f, 0x0e},
                                                    {0x94, 0x67, 0xbd},
                                                    {0x8c, 0x56, 0x4b},
                                                    {0xe3, 0x77, 0xc2},
                                                    {0x7f, 0x7f, 0x7f},
                                                    {0xbc, 0xbd, 0x22},
                                                    {0x17, 0xbe, 0xcf}}};
  return kPalette[i % kPalette.size()];
}

}  // namespace stiffis::cli::plot
