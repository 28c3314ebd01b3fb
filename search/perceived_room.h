// A scene perceived in one room of the conceptual map (`--scene ROOM=PERCEPTION.json`),
// and the rooms' scenes resolved to the map's areas. Object search derives its
// landmarks from it (search/problem_derivation.h), the map takes its object classes as
// detections (search/scene_detections.h), and relation queries read its marginals
// (search/relation_query.h).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "map/conceptual_map.h"
#include "perception/scene.h"

namespace loci {

// A scene perceived in one room, its poses in the map's frame.
struct PerceivedRoom {
  std::string room;    // "area<A>", or a place id of the room
  Scene scene;
  std::string source;  // where it came from (a file name), for messages
};

// The area each scene belongs to (MapRooms::resolveArea). Throws InvalidArgument for a
// room the map does not have and for a second scene of one area, naming the scene's
// source.
std::map<AreaId, const PerceivedRoom*> perceivedRoomsByArea(const ConceptualMap& map,
                                                            const std::vector<PerceivedRoom>& scenes);

}  // namespace loci
