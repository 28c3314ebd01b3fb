// The ground truth of an area, where a simulated building knows it: the room holding most
// of the area's places, by id and true category. MapReport takes it from whoever knows
// the building (sim/floor_plan.h), so the map does not depend on how buildings are given.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kb/instance/map_types.h"

namespace loci {

struct AreaTruth {
  std::string room;
  std::string category;
};

// The truth of the area made of `places`, or none when no room holds any of them.
using AreaTruthSource = std::function<std::optional<AreaTruth>(const std::vector<PlaceId>& places)>;

}  // namespace loci
