#include "search/perceived_room.h"

#include "engine/base/error.h"
#include "search/map_rooms.h"

namespace loci {

std::map<AreaId, const PerceivedRoom*> perceivedRoomsByArea(const ConceptualMap& map,
                                                            const std::vector<PerceivedRoom>& scenes) {
  std::map<AreaId, const PerceivedRoom*> out;
  for (const PerceivedRoom& s : scenes) {
    const auto a = MapRooms::resolveArea(map, s.room);
    LOCI_REQUIRE(a.has_value(), "no room '" + s.room + "' in the map for the scene " + s.source +
                                    " (expected area<A> or the id of a place in an area)");
    LOCI_REQUIRE(out.emplace(*a, &s).second,
                 "a second scene for room '" + s.room + "' (area" + std::to_string(*a) + ", " + s.source + ")");
  }
  return out;
}

}  // namespace loci
