// A synthetic building of N rooms in a grid, joined by doors, as one instance-update
// stream: the map at building scale for benchmarks (bench/bench_map_scale.cpp) and the
// incremental-against-batch tests. Rows = round(sqrt(N)); each room is a row of places,
// each place with one seeded random observation of every property, each room one count
// report of its first object class; a door place joins every two neighbouring rooms
// (right and down), so the area graph is a grid with cycles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/instance/instance_update.h"

namespace loci {

struct GridBuildingParams {
  std::size_t rooms = 100;
  std::size_t placesPerRoom = 3;
  std::uint64_t seed = 7;
  double confidence = 0.7;  // of the property observations
};

class GridBuilding {
 public:
  using Params = GridBuildingParams;

  static GridBuilding make(const DefaultKnowledge& k, const Params& p = {});
  // The update records the building is made of, for more of the same.
  static ObserveProperty observation(PlaceId p, const std::string& property, const std::string& label,
                                     double confidence);
  static DetectObject countReport(PlaceId p, const std::string& objectClass, std::size_t count);

  std::vector<InstanceUpdate> updates;
  // The first place of every room; its places are first, first + 1, ...
  std::vector<PlaceId> firstPlace;
  PlaceId nextId = 0;  // the lowest id not used
};

}  // namespace loci
