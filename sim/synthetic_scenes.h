// Deterministic synthetic perception scenes for scene-reasoning tests and benchmarks:
// a few base tables with piles on them (stacks of books, open boxes with books inside,
// lone boxes), built as perception JSON (docs/perception-json.md) so they go through
// the real parser and the geometric ON/IN models.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace loci::testing {

// An open box (bottom plate and four walls, 0.4 x 0.3 x 0.2), bottom at the frame origin.
inline nlohmann::json openBoxGeometry() {
  auto plate = [](double sx, double sy, double sz, double x, double y, double z) {
    return nlohmann::json{{"type", "box"}, {"size", {sx, sy, sz}}, {"position", {x, y, z}}};
  };
  return {{"type", "compound"},
          {"parts",
           {plate(0.4, 0.3, 0.01, 0, 0, 0.005), plate(0.01, 0.3, 0.19, 0.195, 0, 0.105),
            plate(0.01, 0.3, 0.19, -0.195, 0, 0.105), plate(0.38, 0.01, 0.19, 0, 0.145, 0.105),
            plate(0.38, 0.01, 0.19, 0, -0.145, 0.105)}}};
}

// n objects in all: max(1, n / 10) tables (base), the others in piles on them. Pile
// kinds cycle: a stack of up to three books; an open box holding a book; an open box
// holding a stack of two books; a lone open box.
inline nlohmann::json syntheticScene(std::size_t n) {
  nlohmann::json objects = nlohmann::json::array();
  const std::size_t tables = std::max<std::size_t>(1, n / 10);
  const double top = 0.725;  // table tops: a 0.05 slab centred at z = 0.7
  for (std::size_t t = 0; t < tables && objects.size() < n; ++t)
    objects.push_back({{"id", "table" + std::to_string(t)},
                       {"class", "table"},
                       {"base", true},
                       {"geometry", {{"type", "box"}, {"size", {1.5, 1.0, 0.05}}}},
                       {"pose", {{"position", {3.0 * static_cast<double>(t), 0.0, 0.7}}}}});
  std::size_t books = 0, boxes = 0, pile = 0;
  auto book = [&](double x, double y, double z) {
    objects.push_back({{"id", "book" + std::to_string(books++)},
                       {"class", "book"},
                       {"geometry", {{"type", "box"}, {"size", {0.2, 0.15, 0.03}}}},
                       {"pose", {{"position", {x, y, z}}}}});
  };
  auto box = [&](double x, double y, double z) {
    objects.push_back({{"id", "box" + std::to_string(boxes++)},
                       {"class", "box"},
                       {"geometry", openBoxGeometry()},
                       {"pose", {{"position", {x, y, z}}}}});
  };
  while (objects.size() < n) {
    // Pile slots: 3 x 2 per table, 0.45 m apart, tables filled in turn.
    // (Piles average two objects, so n / 10 tables of six slots never run out.)
    const std::size_t t = pile % tables, slot = (pile / tables) % 6;
    const double x = 3.0 * static_cast<double>(t) - 0.45 + 0.45 * static_cast<double>(slot % 3);
    const double y = -0.25 + 0.5 * static_cast<double>(slot / 3);
    const double z0 = top;
    const std::size_t left = n - objects.size();
    switch (pile % 4) {
      case 0:
        for (std::size_t k = 0; k < std::min<std::size_t>(3, left); ++k) book(x, y, z0 + 0.015 + 0.03 * double(k));
        break;
      case 1:
        box(x, y, z0);
        if (left > 1) book(x, y, z0 + 0.01 + 0.015);
        break;
      case 2:
        box(x, y, z0);
        for (std::size_t k = 0; k + 1 < std::min<std::size_t>(3, left); ++k) book(x, y, z0 + 0.025 + 0.03 * double(k));
        break;
      default: box(x, y, z0); break;
    }
    ++pile;
  }
  return {{"objects", objects}};
}

}  // namespace loci::testing
