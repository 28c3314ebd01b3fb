// Short-term knowledge of one building: the places the robot created, the edges it
// travelled, which places are doors, and the property observations and object detections
// made at places. A plain store with checked mutation; segmentation into areas lives in
// MapSegmenter and MapState.
#pragma once

#include <iosfwd>
#include <map>
#include <set>
#include <vector>

#include "kb/instance/map_types.h"

namespace loci {

class InstanceKnowledge {
 public:
  // Throws InvalidArgument on a repeated id.
  void addPlace(const Place& p);
  // Removes the place with its edges, observations and detections.
  void removePlace(PlaceId id);
  // Both places must exist and differ. Returns false when the edge was already there.
  bool addEdge(PlaceId a, PlaceId b);
  bool removeEdge(PlaceId a, PlaceId b);
  void setDoor(PlaceId id, bool door);
  void observe(const PropertyObservation& o);  // the place must exist
  void detect(const ObjectDetection& d);       // the place must exist

  bool hasPlace(PlaceId id) const { return places_.count(id) > 0; }
  const Place& place(PlaceId id) const;  // throws InvalidArgument
  std::vector<Place> places() const;    // by id
  std::size_t numPlaces() const { return places_.size(); }
  const std::set<PlaceId>& neighbours(PlaceId id) const;
  std::vector<std::pair<PlaceId, PlaceId>> edges() const;  // (a < b), sorted
  bool hasEdge(PlaceId a, PlaceId b) const;
  const std::vector<PropertyObservation>& observations() const { return observations_; }
  const std::vector<ObjectDetection>& detections() const { return detections_; }

  void print(std::ostream& os) const;
  bool equals(const InstanceKnowledge& other, double tol = 1e-9) const;

 private:
  std::map<PlaceId, Place> places_;
  std::map<PlaceId, std::set<PlaceId>> adjacency_;
  std::vector<PropertyObservation> observations_;
  std::vector<ObjectDetection> detections_;
};

std::ostream& operator<<(std::ostream& os, const InstanceKnowledge& k);

}  // namespace loci
