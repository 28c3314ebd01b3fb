// The map's segmentation: areas (connected components of non-door places over travelled
// edges) and the area graph, whose edges are doorways. A doorway is a connected cluster
// of door places (usually one); it links every pair of distinct areas that own a
// non-door neighbour of the cluster. Several doorways between the same two areas make
// one area-graph edge (one connectivity factor) listing all their door places.
#pragma once

#include <iosfwd>
#include <unordered_map>
#include <optional>
#include <utility>
#include <vector>

#include "kb/instance/map_types.h"

namespace loci {

struct MapArea {
  AreaId id = 0;
  std::vector<PlaceId> places;  // sorted

  void print(std::ostream& os) const;
  bool equals(const MapArea& other) const { return id == other.id && places == other.places; }
};

struct AreaLink {
  AreaId a = 0, b = 0;            // a < b
  std::vector<PlaceId> doorPlaces;  // sorted

  void print(std::ostream& os) const;
  bool equals(const AreaLink& other) const { return a == other.a && b == other.b && doorPlaces == other.doorPlaces; }
};

class MapSegmentation {
 public:
  MapSegmentation() = default;
  MapSegmentation(std::vector<MapArea> areas, std::vector<AreaLink> links);

  const std::vector<MapArea>& areas() const { return areas_; }  // by id
  const std::vector<AreaLink>& links() const { return links_; }  // by (a, b)
  const MapArea* findArea(AreaId id) const;
  const MapArea& area(AreaId id) const;  // throws InvalidArgument
  // The area of a non-door place; nullopt for door places and unknown places.
  std::optional<AreaId> areaOf(PlaceId p) const;
  // Areas joined to `id` by a doorway.
  std::vector<AreaId> neighbours(AreaId id) const;

  // Local edits for updates whose effect is known without re-segmenting (MapState's
  // fast path): a place joins an existing area; a new area appears.
  void addPlace(AreaId area, PlaceId p);
  void addArea(MapArea a);
  bool hasLink(AreaId a, AreaId b) const;  // a < b
  // The local re-segmentation's edit (kb/instance/map_region_segmenter.h): the areas
  // `gone` and the links `dropped` (a < b) leave, `areas` and `links` come in (a link
  // already there is replaced).
  void replaceRegion(const std::vector<AreaId>& gone, std::vector<MapArea> areas,
                     const std::vector<std::pair<AreaId, AreaId>>& dropped, std::vector<AreaLink> links);

  void print(std::ostream& os) const;
  bool equals(const MapSegmentation& other) const;

 private:
  std::vector<MapArea> areas_;
  std::vector<AreaLink> links_;
  std::unordered_map<PlaceId, AreaId> areaOfPlace_;
};

std::ostream& operator<<(std::ostream& os, const MapSegmentation& s);

}  // namespace loci
