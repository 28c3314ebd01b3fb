// Deterministic scenes at building scale for the scene benchmarks: tables and shelves
// (base objects) in a grid 3 m apart, with piles on them (stacks of books, open boxes
// holding a book, lone boxes), as perception JSON, with the world they were built as
// (each non-base object's support and container), so the exact MAP can be checked.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/synthetic_scenes.h"

namespace loci::testing {

struct BuildingScene {
  nlohmann::json perception;
  // As built, by object id: x rests on support[x]; x is in container[x] ("" if none).
  std::vector<std::string> ids, support, container;
  std::size_t observed = 0;  // objects whose relations come from observations too
};

// n objects in all. Every `observeEvery`-th non-base object (0: none) also gets
// observations of its true On (and In) landmark with p = 0.9: the share perceived
// through observations (they take precedence over geometry for those pairs).
inline BuildingScene buildingScene(std::size_t n, std::size_t observeEvery = 10) {
  BuildingScene out;
  nlohmann::json objects = nlohmann::json::array(), observations = nlohmann::json::array();
  struct Surface {
    std::string id;
    double x, y, top;
  };
  std::vector<Surface> slots;  // free pile slots
  std::size_t units = 0, books = 0, boxes = 0, done = 0;
  auto add = [&](const std::string& id, const std::string& cls, const nlohmann::json& geometry, double x, double y,
                 double z, bool base, const std::string& on, const std::string& in) {
    objects.push_back({{"id", id}, {"class", cls}, {"geometry", geometry}, {"pose", {{"position", {x, y, z}}}}});
    if (base) objects.back()["base"] = true;
    out.ids.push_back(id), out.support.push_back(on), out.container.push_back(in);
    if (base || observeEvery == 0 || ++done % observeEvery != 0) return;
    ++out.observed;
    observations.push_back({{"relation", "On"}, {"args", {id, on}}, {"p", 0.9}});
    if (!in.empty()) observations.push_back({{"relation", "In"}, {"args", {id, in}}, {"p", 0.9}});
  };
  auto slab = [](double sx, double sy, double sz) {
    return nlohmann::json{{"type", "box"}, {"size", {sx, sy, sz}}};
  };
  auto furnish = [&] {  // a table (6 slots) or a shelf of three boards (2 slots each)
    const double ux = 3.0 * static_cast<double>(units % 20), uy = 3.0 * static_cast<double>(units / 20);
    const std::string u = std::to_string(units);
    if (units++ % 2 == 0) {
      add("table" + u, "table", slab(1.5, 1.0, 0.05), ux, uy, 0.7, true, "", "");
      for (int s = 0; s < 6; ++s) slots.push_back({"table" + u, ux - 0.45 + 0.45 * (s % 3), uy - 0.25 + 0.5 * (s / 3), 0.725});
    } else {
      for (int b = 0; b < 3; ++b) {
        const std::string id = "shelf" + u + "_board" + std::to_string(b);
        add(id, "shelf", slab(1.0, 0.4, 0.02), ux, uy, 0.4 + 0.4 * b, true, "", "");
        for (int s = 0; s < 2; ++s) slots.push_back({id, ux - 0.25 + 0.5 * s, uy, 0.41 + 0.4 * b});
      }
    }
  };
  const nlohmann::json book = slab(0.2, 0.15, 0.03);
  for (std::size_t pile = 0; objects.size() < n; ++pile) {
    if (slots.empty()) {
      furnish();
      continue;
    }
    const Surface s = slots.back();
    slots.pop_back();
    const std::size_t left = n - objects.size();
    const std::string box = "box" + std::to_string(boxes);
    switch (pile % 3) {
      case 0: {  // a stack of up to three books
        std::string below = s.id;
        for (std::size_t k = 0; k < std::min<std::size_t>(3, left); ++k) {
          const std::string id = "book" + std::to_string(books++);
          add(id, "book", book, s.x, s.y, s.top + 0.015 + 0.03 * double(k), false, below, "");
          below = id;
        }
        break;
      }
      case 1:  // an open box with a book inside, on its bottom
        ++boxes;
        add(box, "box", openBoxGeometry(), s.x, s.y, s.top, false, s.id, "");
        if (left > 1) add("book" + std::to_string(books++), "book", book, s.x, s.y, s.top + 0.025, false, box, box);
        break;
      default:
        ++boxes;
        add(box, "box", openBoxGeometry(), s.x, s.y, s.top, false, s.id, "");
        break;
    }
  }
  out.perception = {{"objects", objects}, {"observations", observations}};
  return out;
}

}  // namespace loci::testing
