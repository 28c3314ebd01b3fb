#include "sim/floor_plan.h"

#include <fstream>
#include <ostream>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "engine/base/json_access.h"

namespace loci {

using namespace json_access;

FloorPlan FloorPlan::fromJson(const nlohmann::json& j, const DefaultKnowledge* k) {
  allowKeys(j, "", {"comment", "rooms", "places", "edges", "exploration"});
  FloorPlan fp;
  const Json& rooms = member(j, "", "rooms");
  requireArray(rooms, "/rooms");
  std::map<std::string, std::size_t> roomIndex;
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const std::string p = at("/rooms", i);
    allowKeys(rooms[i], p, {"id", "category", "properties"});
    PlanRoom r;
    r.id = string(member(rooms[i], p, "id"), at(p, "id"));
    if (!roomIndex.emplace(r.id, i).second) throw DataError(at(p, "id"), "room '" + r.id + "' given twice");
    r.category = string(member(rooms[i], p, "category"), at(p, "category"));
    if (k && !k->categoryIndex(r.category))
      throw DataError(at(p, "category"), "unknown room category '" + r.category + "'");
    if (const Json* props = optionalMember(rooms[i], "properties")) {
      requireObject(*props, at(p, "properties"));
      for (const auto& [name, v] : props->items()) {
        const std::string vp = at(at(p, "properties"), name);
        const std::string value = string(v, vp);
        if (k) {
          const PropertyModel* pm = k->findProperty(name);
          if (!pm) throw DataError(vp, "unknown property '" + name + "'");
          if (!pm->valueIndex(value)) throw DataError(vp, "property '" + name + "' has no value '" + value + "'");
        }
        r.properties[name] = value;
      }
    }
    fp.rooms_.push_back(std::move(r));
  }
  const Json& places = member(j, "", "places");
  requireArray(places, "/places");
  for (std::size_t i = 0; i < places.size(); ++i) {
    const std::string p = at("/places", i);
    allowKeys(places[i], p, {"id", "x", "y", "door", "room"});
    PlanPlace pl;
    pl.id = id(member(places[i], p, "id"), at(p, "id"));
    if (!fp.index_.emplace(pl.id, i).second) throw DataError(at(p, "id"), "place " + std::to_string(pl.id) + " given twice");
    pl.x = number(member(places[i], p, "x"), at(p, "x"));
    pl.y = number(member(places[i], p, "y"), at(p, "y"));
    if (const Json* d = optionalMember(places[i], "door")) pl.door = boolean(*d, at(p, "door"));
    const Json* room = optionalMember(places[i], "room");
    if (pl.door && room) throw DataError(at(p, "room"), "door places belong to no room");
    if (!pl.door) {
      if (!room) throw DataError(p, "missing 'room'");
      const std::string rid = string(*room, at(p, "room"));
      const auto it = roomIndex.find(rid);
      if (it == roomIndex.end()) throw DataError(at(p, "room"), "unknown room '" + rid + "'");
      pl.room = it->second;
    }
    fp.places_.push_back(pl);
  }
  std::set<std::pair<PlaceId, PlaceId>> edgeSet;
  for (const auto& [a, b] : placeEdges(j, [&](PlaceId id) { return fp.index_.count(id) > 0; })) {
    fp.edges_.emplace_back(a, b);
    edgeSet.insert({std::min(a, b), std::max(a, b)});
  }
  const Json& ex = member(j, "", "exploration");
  requireArray(ex, "/exploration");
  if (ex.empty()) throw DataError("/exploration", "the exploration visits no place");
  for (std::size_t i = 0; i < ex.size(); ++i) {
    const std::string p = at("/exploration", i);
    const PlaceId v = id(ex[i], p);
    if (!fp.index_.count(v)) throw DataError(p, "unknown place " + std::to_string(v));
    if (i > 0) {
      const PlaceId u = fp.exploration_.back();
      if (u == v || !edgeSet.count({std::min(u, v), std::max(u, v)}))
        throw DataError(p, "no edge from place " + std::to_string(u) + " to place " + std::to_string(v));
    }
    fp.exploration_.push_back(v);
  }
  return fp;
}

FloorPlan FloorPlan::fromFile(const std::string& path, const DefaultKnowledge* k) {
  const Json j = readJsonFile(path, "floor plan");
  return fromJson(j, k);
}

const PlanPlace& FloorPlan::place(PlaceId id) const {
  const auto it = index_.find(id);
  if (it == index_.end()) throw InvalidArgument("no place " + std::to_string(id) + " in the floor plan");
  return places_[it->second];
}

std::optional<std::size_t> FloorPlan::majorityRoom(const std::vector<PlaceId>& places) const {
  std::map<std::size_t, std::size_t> votes;
  for (PlaceId p : places) {
    const auto it = index_.find(p);
    if (it != index_.end() && places_[it->second].room) ++votes[*places_[it->second].room];
  }
  std::optional<std::size_t> best;
  for (const auto& [room, n] : votes)
    if (!best || n > votes[*best]) best = room;
  return best;
}

void FloorPlan::print(std::ostream& os) const {
  os << "floor plan: " << rooms_.size() << " rooms, " << places_.size() << " places, " << edges_.size()
     << " edges, exploration of " << exploration_.size() << " steps\n";
  for (std::size_t r = 0; r < rooms_.size(); ++r) {
    os << "  " << rooms_[r].id << ": " << rooms_[r].category << ", " << placesOf(r).size() << " places";
    for (const auto& [prop, v] : rooms_[r].properties) os << ", " << prop << " " << v;
    os << "\n";
  }
}

std::vector<PlaceId> FloorPlan::placesOf(std::size_t room) const {
  std::vector<PlaceId> out;
  for (const auto& [id, i] : index_)
    if (places_[i].room == room) out.push_back(id);
  return out;
}

}  // namespace loci
