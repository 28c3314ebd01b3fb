// Colours for categories, shared by the belief plot and the area graph so that a category
// has the same colour in both pictures (a 12-colour qualitative palette, then cycling).
#pragma once

#include <cstddef>
#include <string>

namespace loci::viz {

struct Rgb {
  double r = 0, g = 0, b = 0;  // in [0, 1]
};

Rgb categoryColour(std::size_t index);
// "#rrggbb", for DOT; `lighten` in [0, 1] mixes towards white (node fills).
std::string categoryHex(std::size_t index, double lighten = 0.0);

}  // namespace loci::viz
