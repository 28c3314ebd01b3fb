// Helpers for the conceptual-map tests: the knowledge bases, and building instance
// updates by hand.
#pragma once

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "kb/instance/instance_update.h"
#include "kb/default/knowledge_base.h"
#include "map/conceptual_map.h"
#include "sim/grid_building.h"

namespace loci::maptest {

inline std::string root() { return LOCI_SOURCE_DIR; }

inline KnowledgeBase defaultKb() { return KnowledgeBase::load({KnowledgeBase::defaultFile()}); }
// The default plus the shipped site layer (two computers expected in a double office).
inline KnowledgeBase siteKb() {
  return KnowledgeBase::load({KnowledgeBase::defaultFile(), root() + "/examples/map/site-example.yaml"});
}

inline InstanceUpdate place(PlaceId id, double x, double y, bool door = false) {
  return AddPlace{Place{id, x, y, door}, std::nullopt};
}
inline InstanceUpdate placeFrom(PlaceId id, PlaceId from, bool door = false) {
  return AddPlace{Place{id, static_cast<double>(id), 0.0, door}, from};
}
inline InstanceUpdate edge(PlaceId a, PlaceId b) { return AddEdge{a, b}; }
inline InstanceUpdate label(PlaceId p, const std::string& property, const std::string& value, double confidence) {
  return GridBuilding::observation(p, property, value, confidence);
}
inline InstanceUpdate count(PlaceId p, const std::string& cls, std::size_t n) {
  return GridBuilding::countReport(p, cls, n);
}

// The area graph has no cycle.
inline bool isForest(const ConceptualMap& m) {
  std::map<AreaId, AreaId> parent;
  for (AreaId a : m.areas()) parent[a] = a;
  auto find = [&](AreaId x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& l : m.categoryGraph().links()) {
    const AreaId ra = find(l.a), rb = find(l.b);
    if (ra == rb) return false;
    parent[ra] = rb;
  }
  return true;
}

// A 3 x 3 grid of two-place rooms with doors between grid neighbours (an area graph
// with cycles); doors are opened (unmarked: the rooms merge) and closed again (split),
// with random observations of the knowledge's properties in between.
inline std::vector<InstanceUpdate> gridScenario(std::uint64_t seed, const DefaultKnowledge& k) {
  std::mt19937_64 rng(seed);
  std::vector<InstanceUpdate> us;
  std::vector<PlaceId> rooms;
  auto p1 = [](int i, int j) { return static_cast<PlaceId>(10 * (3 * i + j) + 1); };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      us.push_back(place(p1(i, j), 4.0 * j, 4.0 * i));
      us.push_back(AddPlace{Place{p1(i, j) + 1, 4.0 * j + 1, 4.0 * i, false}, p1(i, j)});
      rooms.push_back(p1(i, j));
    }
  std::vector<PlaceId> doors;
  PlaceId d = 200;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (j + 1 < 3) {
        us.push_back(AddPlace{Place{d, 4.0 * j + 2.5, 4.0 * i, true}, p1(i, j) + 1});
        us.push_back(edge(d, p1(i, j + 1)));
        doors.push_back(d++);
      }
      if (i + 1 < 3) {
        us.push_back(AddPlace{Place{d, 4.0 * j, 4.0 * i + 2, true}, p1(i, j)});
        us.push_back(edge(d, p1(i + 1, j)));
        doors.push_back(d++);
      }
    }
  std::vector<std::pair<std::string, std::vector<std::string>>> props;
  for (const PropertyModel& p : k.properties()) props.emplace_back(p.name(), p.values());
  const std::vector<std::string> classes = {"book", "computer", "robot"};
  std::vector<PlaceId> added;  // non-door places added so far
  auto randomEvidence = [&]() {
    const PlaceId at = added[rng() % added.size()];
    if (rng() % 3 == 0) return count(at, classes[rng() % classes.size()], rng() % 3);
    const auto& [name, values] = props[rng() % props.size()];
    return label(at, name, values[rng() % values.size()], 0.5 + 0.4 * static_cast<double>(rng() % 100) / 100.0);
  };
  std::vector<InstanceUpdate> out;
  for (const auto& u : us) {
    out.push_back(u);
    if (const auto* a = std::get_if<AddPlace>(&u.get()); a && !a->place.door) added.push_back(a->place.id);
    if (rng() % 2) out.push_back(randomEvidence());
  }
  std::vector<PlaceId> opened;
  for (int t = 0; t < 12; ++t) {
    if (!opened.empty() && rng() % 3 == 0) {
      out.push_back(MarkDoor{opened.back(), true});
      opened.pop_back();
    } else {
      const PlaceId door = doors[rng() % doors.size()];
      if (std::find(opened.begin(), opened.end(), door) == opened.end()) {
        out.push_back(MarkDoor{door, false});
        opened.push_back(door);
      }
    }
    out.push_back(randomEvidence());
  }
  return out;
}

}  // namespace loci::maptest
