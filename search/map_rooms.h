// The rooms of an object-search problem derived from the conceptual map
// (docs/object-search.md, "Where the numbers come from"): one per area of the map and,
// behind each frontier, one placeholder (search/frontier.h), each with the box the
// geometric side searches, where the robot enters it, its category belief, and the
// travel between rooms over the map's places.
//
//  - An area's box: the bounding rectangle of its places grown by `margin` on every
//    side (places are dropped along free space, so the walls lie beyond them; the
//    default is half the 1.5 m place spacing of the shipped plans), from the floor at
//    z = 0 to `ceiling`; then grown to hold every object of a scene perceived there
//    (poses in the map's frame, z up from the floor). Perceived objects with a shape are
//    obstacles (compound shapes hollow: they may hold objects). The free floor, where
//    views are taken, is SearchRegion::reachable: the robot's radius from the walls and
//    from every obstacle's footprint.
//  - A placeholder's box: placeholderWidth x placeholderDepth x ceiling, empty.
//  - The entry: an area's place nearest the mean of its places (ties: the smaller id);
//    a placeholder's centre. Strategy costs start there.
//  - Travel (metres): between two areas joined by a doorway, the shortest path over the
//    travelled edges (straight lines between places) from one entry place to the other;
//    between a placeholder and its neighbour, the path from the neighbour's entry place
//    to the frontier's first door place plus placeholderDepth / 2.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "map/conceptual_map.h"
#include "perception/scene.h"
#include "search/frontier.h"
#include "search/problem.h"
#include "search/search_region.h"

namespace loci {

struct MapRoomsParams {
  double margin = 0.75;   // metres around an area's places
  double ceiling = 2.5;   // metres
  bool placeholders = true;
  double placeholderWidth = 4.0;
  double placeholderDepth = 4.0;
};

struct SearchRoom {
  std::string id;                   // "area<A>" or "placeholder<first door place>"
  std::optional<AreaId> area;       // none for a placeholder
  std::optional<Frontier> frontier;  // a placeholder's
  SearchRegion region;
  Eigen::Vector2d entry = Eigen::Vector2d::Zero();
  std::vector<double> categoryBelief;  // the map's, or the placeholder's from its neighbour

  bool placeholder() const { return !area.has_value(); }
};

class MapRooms {
 public:
  using Params = MapRoomsParams;

  // `scenes`: the scene perceived in an area, if any. Throws InvalidArgument for a
  // scene in an unknown area or bad parameters.
  MapRooms(const ConceptualMap& map, const std::map<AreaId, Scene>& scenes, Params params = {});

  const std::vector<SearchRoom>& rooms() const { return rooms_; }
  std::optional<std::size_t> find(const std::string& id) const;
  std::optional<std::size_t> findArea(AreaId area) const;
  // Travel between rooms (TravelLeg places are room indices).
  const std::vector<search::TravelLeg>& travel() const { return travel_; }

  // The area a room name stands for: "area<A>", or a place id (the area holding that
  // non-door place). None when neither fits.
  static std::optional<AreaId> resolveArea(const ConceptualMap& map, const std::string& name);
  // The area's place nearest `point` (ties: the smaller id), and its entry: the place
  // nearest the mean of its places.
  static PlaceId nearestPlace(const InstanceKnowledge& k, const MapArea& a, const Eigen::Vector2d& point);
  static PlaceId entryPlace(const InstanceKnowledge& k, const MapArea& a);

 private:
  std::vector<SearchRoom> rooms_;
  std::vector<search::TravelLeg> travel_;
};

}  // namespace loci
