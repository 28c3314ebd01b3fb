#include "sim/floor_plan.h"

#include <ostream>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_access.h"
#include "engine/base/json_file.h"
#include "kb/instance/instance_json.h"

namespace loci {

using json_access::Json;
using json_access::Node;

namespace {

// `index` maps the ids of the rooms read so far to their position.
PlanRoom readRoom(const Node& r, std::map<std::string, std::size_t>& index, const DefaultKnowledge* k) {
  r.allowKeys({"id", "category", "properties"});
  PlanRoom room;
  room.id = r["id"].string();
  if (!index.emplace(room.id, index.size()).second) r["id"].fail("room '" + room.id + "' given twice");
  const Node category = r["category"];
  room.category = category.string();
  if (k && !k->categoryIndex(room.category)) category.fail("unknown room category '" + room.category + "'");
  if (const auto props = r.find("properties"))
    for (const auto& [name, v] : props->members()) {
      const std::string value = v.string();
      if (k) {
        const PropertyModel* pm = k->findProperty(name);
        if (!pm) v.fail("unknown property '" + name + "'");
        if (!pm->valueIndex(value)) v.fail("property '" + name + "' has no value '" + value + "'");
      }
      room.properties[name] = value;
    }
  return room;
}

}  // namespace

FloorPlan FloorPlan::fromJson(const nlohmann::json& j, const DefaultKnowledge* k) {
  const Node doc(j);
  doc.allowKeys({"comment", "rooms", "places", "edges", "exploration"});
  FloorPlan fp;
  std::map<std::string, std::size_t> roomIndex;
  for (const Node& r : doc["rooms"].elements()) fp.rooms_.push_back(readRoom(r, roomIndex, k));
  for (const Node& p : doc["places"].elements()) {
    p.allowKeys({"id", "x", "y", "door", "room"});
    PlanPlace pl;
    pl.id = p["id"].id();
    if (!fp.index_.emplace(pl.id, fp.places_.size()).second)
      p["id"].fail("place " + std::to_string(pl.id) + " given twice");
    pl.x = p["x"].number();
    pl.y = p["y"].number();
    if (const auto d = p.find("door")) pl.door = d->boolean();
    const std::optional<Node> room = p.find("room");
    if (pl.door && room) room->fail("door places belong to no room");
    if (!pl.door) {
      if (!room) p.fail("missing 'room'");
      const std::string rid = room->string();
      const auto it = roomIndex.find(rid);
      if (it == roomIndex.end()) room->fail("unknown room '" + rid + "'");
      pl.room = it->second;
    }
    fp.places_.push_back(pl);
  }
  std::set<std::pair<PlaceId, PlaceId>> edgeSet;
  for (const auto& [a, b] : readPlaceEdges(doc, [&](PlaceId id) { return fp.index_.count(id) > 0; })) {
    fp.edges_.emplace_back(a, b);
    edgeSet.insert({std::min(a, b), std::max(a, b)});
  }
  const Node ex = doc["exploration"];
  const std::vector<Node> steps = ex.elements();
  if (steps.empty()) ex.fail("the exploration visits no place");
  for (const Node& step : steps) {
    const PlaceId v = step.id();
    if (!fp.index_.count(v)) step.fail("unknown place " + std::to_string(v));
    if (!fp.exploration_.empty()) {
      const PlaceId u = fp.exploration_.back();
      if (u == v || !edgeSet.count({std::min(u, v), std::max(u, v)}))
        step.fail("no edge from place " + std::to_string(u) + " to place " + std::to_string(v));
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

std::optional<AreaTruth> FloorPlan::truthOf(const std::vector<PlaceId>& places) const {
  const auto room = majorityRoom(places);
  if (!room) return std::nullopt;
  return AreaTruth{rooms_[*room].id, rooms_[*room].category};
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
