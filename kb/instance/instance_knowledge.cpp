#include "kb/instance/instance_knowledge.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>

#include "engine/base/error.h"

namespace loci {

namespace {
std::string name(PlaceId id) { return "place " + std::to_string(id); }
}  // namespace

void InstanceKnowledge::addPlace(const Place& p) {
  LOCI_REQUIRE(std::isfinite(p.x) && std::isfinite(p.y), name(p.id) + " has a non-finite position");
  LOCI_REQUIRE(!hasPlace(p.id), name(p.id) + " already exists");
  places_[p.id] = p;
  adjacency_[p.id];
}

void InstanceKnowledge::removePlace(PlaceId id) {
  LOCI_REQUIRE(hasPlace(id), name(id) + " does not exist");
  for (PlaceId n : adjacency_[id]) adjacency_[n].erase(id);
  adjacency_.erase(id);
  places_.erase(id);
  std::erase_if(observations_, [id](const PropertyObservation& o) { return o.place == id; });
  std::erase_if(detections_, [id](const ObjectDetection& d) { return d.place == id; });
}

bool InstanceKnowledge::addEdge(PlaceId a, PlaceId b) {
  LOCI_REQUIRE(hasPlace(a), name(a) + " does not exist");
  LOCI_REQUIRE(hasPlace(b), name(b) + " does not exist");
  LOCI_REQUIRE(a != b, "an edge needs two different places (" + name(a) + ")");
  const bool added = adjacency_[a].insert(b).second;
  adjacency_[b].insert(a);
  return added;
}

bool InstanceKnowledge::removeEdge(PlaceId a, PlaceId b) {
  if (!hasPlace(a) || !hasPlace(b)) return false;
  const bool removed = adjacency_[a].erase(b) > 0;
  adjacency_[b].erase(a);
  return removed;
}

void InstanceKnowledge::setDoor(PlaceId id, bool door) {
  LOCI_REQUIRE(hasPlace(id), name(id) + " does not exist");
  places_[id].door = door;
}

void InstanceKnowledge::observe(const PropertyObservation& o) {
  LOCI_REQUIRE(hasPlace(o.place), "observation at unknown " + name(o.place));
  LOCI_REQUIRE(!o.property.empty(), "observation without a property");
  observations_.push_back(o);
}

void InstanceKnowledge::detect(const ObjectDetection& d) {
  LOCI_REQUIRE(hasPlace(d.place), "detection at unknown " + name(d.place));
  LOCI_REQUIRE(!d.objectClass.empty(), "detection without an object class");
  detections_.push_back(d);
}

const Place& InstanceKnowledge::place(PlaceId id) const {
  const auto it = places_.find(id);
  if (it == places_.end()) throw InvalidArgument(name(id) + " does not exist");
  return it->second;
}

std::vector<Place> InstanceKnowledge::places() const {
  std::vector<Place> out;
  out.reserve(places_.size());
  for (const auto& [id, p] : places_) out.push_back(p);
  return out;
}

const std::set<PlaceId>& InstanceKnowledge::neighbours(PlaceId id) const {
  const auto it = adjacency_.find(id);
  if (it == adjacency_.end()) throw InvalidArgument(name(id) + " does not exist");
  return it->second;
}

std::vector<std::pair<PlaceId, PlaceId>> InstanceKnowledge::edges() const {
  std::vector<std::pair<PlaceId, PlaceId>> out;
  for (const auto& [a, ns] : adjacency_)
    for (PlaceId b : ns)
      if (a < b) out.emplace_back(a, b);
  return out;
}

bool InstanceKnowledge::hasEdge(PlaceId a, PlaceId b) const {
  const auto it = adjacency_.find(a);
  return it != adjacency_.end() && it->second.count(b) > 0;
}

void InstanceKnowledge::print(std::ostream& os) const {
  for (const auto& [id, p] : places_) {
    p.print(os);
    os << "\n";
  }
  for (const auto& [a, b] : edges()) os << "edge " << a << " - " << b << "\n";
  for (const auto& o : observations_) {
    o.print(os);
    os << "\n";
  }
  for (const auto& d : detections_) {
    d.print(os);
    os << "\n";
  }
}

bool InstanceKnowledge::equals(const InstanceKnowledge& other, double tol) const {
  if (places_.size() != other.places_.size() || edges() != other.edges() ||
      observations_.size() != other.observations_.size() || detections_.size() != other.detections_.size())
    return false;
  for (const auto& [id, p] : places_) {
    const auto it = other.places_.find(id);
    if (it == other.places_.end() || !p.equals(it->second, tol)) return false;
  }
  for (std::size_t i = 0; i < observations_.size(); ++i)
    if (!observations_[i].equals(other.observations_[i], tol)) return false;
  for (std::size_t i = 0; i < detections_.size(); ++i)
    if (!detections_[i].equals(other.detections_[i])) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const InstanceKnowledge& k) {
  k.print(os);
  return os;
}

}  // namespace loci
