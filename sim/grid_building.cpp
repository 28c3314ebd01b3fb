#include "sim/grid_building.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"

namespace loci {

ObserveProperty GridBuilding::observation(PlaceId p, const std::string& property, const std::string& label,
                                          double confidence) {
  PropertyObservation o;
  o.place = p;
  o.property = property;
  o.form = PropertyObservation::Form::Label;
  o.label = label;
  o.confidence = confidence;
  return ObserveProperty{o};
}

DetectObject GridBuilding::countReport(PlaceId p, const std::string& objectClass, std::size_t count) {
  ObjectDetection d;
  d.place = p;
  d.objectClass = objectClass;
  d.form = ObjectDetection::Form::Count;
  d.count = count;
  return DetectObject{d};
}

GridBuilding GridBuilding::make(const DefaultKnowledge& k, const Params& p) {
  if (p.rooms == 0 || p.placesPerRoom == 0) throw InvalidArgument("grid building: needs at least one room and place");
  if (k.objectClasses().empty()) throw InvalidArgument("grid building: the knowledge has no object class");
  const std::size_t rows = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(std::sqrt(p.rooms))));
  const std::size_t cols = (p.rooms + rows - 1) / rows;
  const std::size_t np = p.placesPerRoom;
  GridBuilding g;
  SeededRandom rng(p.seed);
  PlaceId id = 1;
  auto at = [&](std::size_t i) { return std::make_pair(4.0 * static_cast<double>(i % cols), 4.0 * static_cast<double>(i / cols)); };
  for (std::size_t i = 0; i < p.rooms; ++i) {
    const auto [x, y] = at(i);
    g.firstPlace.push_back(id);
    for (std::size_t q = 0; q < np; ++q, ++id) {
      g.updates.push_back(AddPlace{Place{id, x + static_cast<double>(q), y, false},
                                   q == 0 ? std::nullopt : std::optional<PlaceId>(id - 1)});
      for (const auto& pm : k.properties())
        g.updates.push_back(observation(id, pm.name(), pm.values()[rng.index(pm.numValues())], p.confidence));
    }
    g.updates.push_back(countReport(g.firstPlace.back(), k.objectClasses().front().name(), rng.index(3)));
  }
  auto door = [&](PlaceId from, PlaceId to, double x, double y) {
    g.updates.push_back(AddPlace{Place{id, x, y, true}, from});
    g.updates.push_back(AddEdge{id++, to});
  };
  const PlaceId last = static_cast<PlaceId>(np - 1), mid = static_cast<PlaceId>(np / 2);
  for (std::size_t i = 0; i < p.rooms; ++i) {
    const auto [x, y] = at(i);
    if (i % cols + 1 < cols && i + 1 < p.rooms) door(g.firstPlace[i] + last, g.firstPlace[i + 1], x + 3, y);
    if (i + cols < p.rooms) door(g.firstPlace[i] + mid, g.firstPlace[i + cols] + mid, x + 1, y + 2);
  }
  g.nextId = id;
  return g;
}

}  // namespace loci
