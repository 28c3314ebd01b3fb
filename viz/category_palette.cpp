#include "viz/category_palette.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace loci::viz {

namespace {
constexpr std::array<unsigned, 12> kPalette = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd, 0x8c564b,
                                               0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf, 0x000080, 0xb8860b};
}  // namespace

Rgb categoryColour(std::size_t index) {
  const unsigned c = kPalette[index % kPalette.size()];
  return Rgb{((c >> 16) & 0xff) / 255.0, ((c >> 8) & 0xff) / 255.0, (c & 0xff) / 255.0};
}

std::string categoryHex(std::size_t index, double lighten) {
  const Rgb c = categoryColour(index);
  const auto mix = [&](double v) { return static_cast<int>(std::lround(255 * (v + (1 - v) * lighten))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(c.r), mix(c.g), mix(c.b));
  return buf;
}

}  // namespace loci::viz
