// Relation queries on the conceptual map and its rooms' scenes: P(book ON table IN area3)
// (docs/object-search.md, "Relation queries"; `loci map run --query`).
//
// Syntax: TARGET (ON|IN NAME)* IN ROOM, words separated by spaces (ON and IN in any
// case): "book IN area3", "book ON table IN area3", "book IN box ON table IN 7". ROOM
// is area<A> or the id of a place in an area. A NAME is an object id of the room's
// scene (the perceived "table1") or a class ("table": any landmark of that class); the
// TARGET is an object id of the scene or a class: a class the scene holds exactly one
// object of stands for that object, a class it holds none of for an object of the class
// not perceived (several are ambiguous: InvalidArgument naming them).
//
// Meaning: P(query) = q * w, where
//   q = P(the area holds at least one object of the target's class), the map's presence
//       (ConceptualMap::presence, with the scenes' detections if the caller applied them,
//       search/scene_detections.h);
//   w = P(the target is directly ON|IN the first named landmark, that one directly ON|IN
//       the second, ... | an object of the target's class is in the room): the sum of
//       the weights of the room's chains (search/configuration_prior.h, built with
//       maxLinks = the query's links) whose links are the query's, relation by
//       relation, each landmark that object or one of that class. The last landmark is
//       in the room and may stand on anything (the chains stop at the query's length,
//       the last object IN the room with all its mass). A link's weight is the scene
//       reasoner's P(On|In(x, y)) when both objects were perceived in the room's scene,
//       else P(class x ON|IN class y) (the knowledge's relation priors) times the
//       landmark's presence, spread over the room's landmarks of its class.
// The room's landmarks are those object search uses (search/room_landmarks.h): the
// scene's classed objects with a shape (not of the target's class), or in a room without
// a scene one per class the priors list from the target's class with an object-class
// model, with the map's presence.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "map/conceptual_map.h"
#include "perception/spatial_relation.h"
#include "scene/scene_reasoner.h"
#include "search/perceived_room.h"

namespace loci {

struct RelationQueryParams {
  SceneReasonerParams scene;  // the scenes' marginals, as object search computes them
};

struct RelationQueryLink {
  SpatialRelation relation = SpatialRelation::On;  // On or In
  std::string name;                                // object id or class
};

struct RelationAnswer {
  std::string query;                        // the text asked
  AreaId area = 0;
  std::string targetClass;
  std::optional<std::string> targetObject;  // the perceived object the target stands for
  bool perceivedRoom = false;               // the room has a scene
  double presence = 0.0;                    // q
  double chain = 0.0;                       // w
  double probability = 0.0;                 // q * w
  std::vector<std::string> notes;           // landmark classes left out

  // {"query", "area", "target_class", "target_object" (or null), "perceived_room",
  //  "presence", "chain", "p", "notes"}
  nlohmann::ordered_json toJson() const;
  // "P(book ON table IN area3) = 0.42  (presence 0.9 x chain 0.47; book1 perceived)"
  void print(std::ostream& os) const;
};

class RelationQuery {
 public:
  using Params = RelationQueryParams;

  // Throws InvalidArgument saying what was expected for text that is not
  // TARGET (ON|IN NAME)* IN ROOM.
  static RelationQuery parse(const std::string& text);

  const std::string& text() const { return text_; }
  const std::string& target() const { return target_; }
  const std::vector<RelationQueryLink>& links() const { return links_; }
  const std::string& room() const { return room_; }

  // The answer on `map` (which should hold the scenes' detections already). Throws
  // InvalidArgument for an unknown room, an ambiguous target, a target class without an
  // object-class model, a name that is neither an object of the room's scene nor a
  // class the knowledge or the scene knows; the scenes' errors as RoomLandmarks does.
  RelationAnswer probability(const ConceptualMap& map, const std::vector<PerceivedRoom>& scenes,
                             const Params& params = {}) const;

 private:
  std::string text_, target_, room_;
  std::vector<RelationQueryLink> links_;
};

}  // namespace loci
