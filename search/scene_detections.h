// A perceived scene's object classes as object detections of the conceptual map, for
// the area the scene belongs to (docs/conceptual-map.md, "Scenes"):
//  - one count detection per object class seen in the scene, the number of the scene's
//    objects of that class (base objects included: a table is an object of the room);
//  - at one place of the area: the place nearest the mean (x, y) of the scene's objects
//    with a pose (their poses are in the map's frame), else the area's entry place
//    (MapRooms::entryPlace). Count reports at any places of one area add up to the
//    area's count, so the place matters only if the area is later split;
//  - with the knowledge's detector model, as any count report: the scene's classes come
//    from the same kind of classifier (they may be wrong), and a scene covers what the
//    camera saw, not the whole area, so more objects of a class may be there unseen;
//    exact counts would rule that out. Classes the scene does not show get no report (a
//    scene lists what was seen, not what was looked for);
//  - classes without an object-class model in the knowledge (landmarks such as a table,
//    unless a layer models them) and objects without a class are left out with a note,
//    as object search leaves out such landmark classes, instead of refusing the scene.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "kb/instance/instance_update.h"
#include "map/conceptual_map.h"
#include "search/perceived_room.h"

namespace loci {

class SceneDetections {
 public:
  // Throws InvalidArgument for a room the map does not have.
  static SceneDetections of(const ConceptualMap& map, const PerceivedRoom& room);
  // Every scene's; throws InvalidArgument for two scenes of one area too.
  static std::vector<SceneDetections> of(const ConceptualMap& map, const std::vector<PerceivedRoom>& rooms);
  // The updates of all of them, in order, for ConceptualMap::applyAll.
  static std::vector<InstanceUpdate> updates(const std::vector<SceneDetections>& all);

  const std::string& room() const { return room_; }
  const std::string& source() const { return source_; }
  AreaId area() const { return area_; }
  PlaceId place() const { return place_; }
  // By class name.
  const std::vector<ObjectDetection>& detections() const { return detections_; }
  const std::vector<std::string>& notes() const { return notes_; }

  // {"room", "source", "area", "place", "detections": [{"class", "count"}], "notes"}:
  // the detections in the instance file's form plus where they came from.
  nlohmann::ordered_json toJson() const;
  // "scene FILE in area3 (place 8): book 1, box 1" and the notes.
  void print(std::ostream& os) const;

 private:
  std::string room_, source_;
  AreaId area_ = 0;
  PlaceId place_ = 0;
  std::vector<ObjectDetection> detections_;
  std::vector<std::string> notes_;
};

}  // namespace loci
