// A ground-truth building for the exploration demo (docs/map-instances-json.md, "Floor
// plan"): rooms with their true category (and optionally true property values), places
// with positions (door places belong to no room), the edges between places, and a
// scripted exploration: the order in which the robot visits places, each step along an
// edge. Errors are DataError with the JSON path.
#pragma once

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/instance/map_types.h"
#include "map/area_truth.h"

namespace loci {

struct PlanRoom {
  std::string id;
  std::string category;
  std::map<std::string, std::string> properties;  // property -> true value (optional)
};

struct PlanPlace {
  PlaceId id = 0;
  double x = 0, y = 0;
  bool door = false;
  std::optional<std::size_t> room;  // index into rooms(); none for door places
};

class FloorPlan {
 public:
  // With `knowledge`, categories, properties and values are checked against it.
  static FloorPlan fromJson(const nlohmann::json& j, const DefaultKnowledge* knowledge = nullptr);
  static FloorPlan fromFile(const std::string& path, const DefaultKnowledge* knowledge = nullptr);

  const std::vector<PlanRoom>& rooms() const { return rooms_; }
  const std::vector<PlanPlace>& places() const { return places_; }
  const std::vector<std::pair<PlaceId, PlaceId>>& edges() const { return edges_; }
  const std::vector<PlaceId>& exploration() const { return exploration_; }
  const PlanPlace& place(PlaceId id) const;  // throws InvalidArgument
  // Non-door places of a room, by id.
  std::vector<PlaceId> placesOf(std::size_t room) const;
  // The room holding most of `places` (ties: the smaller room index); none when no place
  // is a room place. Gives an area its ground truth.
  std::optional<std::size_t> majorityRoom(const std::vector<PlaceId>& places) const;
  // The majority room of `places` as the map report takes it (MapReport::of).
  std::optional<AreaTruth> truthOf(const std::vector<PlaceId>& places) const;

  void print(std::ostream& os) const;

 private:
  std::vector<PlanRoom> rooms_;
  std::vector<PlanPlace> places_;
  std::map<PlaceId, std::size_t> index_;
  std::vector<std::pair<PlaceId, PlaceId>> edges_;
  std::vector<PlaceId> exploration_;
};

}  // namespace loci
