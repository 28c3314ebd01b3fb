#include "search/relation_query.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "engine/base/error.h"
#include "search/configuration_prior.h"
#include "search/map_rooms.h"
#include "search/room_landmarks.h"

namespace loci {
namespace {

const char* kExpected = "expected TARGET (ON|IN NAME)* IN ROOM, e.g. 'book ON table IN area3'";

std::optional<SpatialRelation> relationWord(std::string w) {
  for (char& c : w) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (w == "ON") return SpatialRelation::On;
  if (w == "IN") return SpatialRelation::In;
  return std::nullopt;
}


// The target resolved against the room's scene.
struct Target {
  std::string objectClass;
  std::optional<std::string> object;
};

Target resolveTarget(const std::string& name, const Scene* scene, AreaId area) {
  if (scene)
    if (const auto i = scene->find(name)) {
      const SceneObject& o = scene->objects[*i];
      LOCI_REQUIRE(!o.objectClass.empty(), "relation query: the perceived object '" + name + "' has no class");
      return {o.objectClass, o.id};
    }
  Target t{name, std::nullopt};
  if (!scene) return t;
  std::vector<std::string> ids;
  for (const SceneObject& o : scene->objects)
    if (o.objectClass == name) ids.push_back(o.id);
  if (ids.size() == 1) t.object = ids.front();
  if (ids.size() > 1) {
    std::string list;
    for (const std::string& id : ids) list += (list.empty() ? "" : ", ") + id;
    throw InvalidArgument("relation query: the scene of area" + std::to_string(area) + " holds several objects of class '" +
                          name + "' (" + list + "): name one");
  }
  return t;
}

// Whether `name` names something the query can be about: a landmark of the room, an
// object class of the knowledge, or a class its relation priors list.
bool knownName(const std::string& name, const std::vector<RoomLandmark>& landmarks, const DefaultKnowledge& k) {
  for (const RoomLandmark& l : landmarks)
    if (l.object.id == name || l.objectClass == name) return true;
  if (k.findObjectClass(name)) return true;
  for (const auto* table : {&k.relations().onTable(), &k.relations().inTable()})
    for (const auto& entry : *table)
      if (entry.first.first == name || entry.first.second == name) return true;
  return false;
}

bool matches(const WeightedChain& c, const std::vector<RelationQueryLink>& links,
             const std::map<std::string, std::string>& classOf) {
  if (c.configuration.links.size() != links.size()) return false;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const ChainLink& l = c.configuration.links[i];
    if (l.relation != links[i].relation) return false;
    if (l.landmark.id != links[i].name && classOf.at(l.landmark.id) != links[i].name) return false;
  }
  return true;
}

}  // namespace

RelationQuery RelationQuery::parse(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  LOCI_REQUIRE(words.size() >= 3 && words.size() % 2 == 1,
               "query '" + text + "': " + kExpected + " (" + std::to_string(words.size()) + " words)");
  LOCI_REQUIRE(!relationWord(words[0]), "query '" + text + "': it starts with a relation; " + kExpected);
  RelationQuery q;
  q.text_ = text;
  q.target_ = words[0];
  for (std::size_t i = 1; i + 1 < words.size(); i += 2) {
    const auto r = relationWord(words[i]);
    LOCI_REQUIRE(r.has_value(), "query '" + text + "': '" + words[i] + "' is not ON or IN; " + kExpected);
    LOCI_REQUIRE(!relationWord(words[i + 1]),
                 "query '" + text + "': a name is missing after '" + words[i] + "'; " + kExpected);
    if (i + 2 == words.size()) {
      LOCI_REQUIRE(*r == SpatialRelation::In, "query '" + text + "': the room comes last, after IN; " + kExpected);
      q.room_ = words[i + 1];
    } else {
      q.links_.push_back({*r, words[i + 1]});
    }
  }
  return q;
}

RelationAnswer RelationQuery::probability(const ConceptualMap& map, const std::vector<PerceivedRoom>& scenes,
                                          const Params& params) const {
  const DefaultKnowledge& k = map.knowledge();
  RelationAnswer out;
  out.query = text_;
  const auto area = MapRooms::resolveArea(map, room_);
  LOCI_REQUIRE(area.has_value(), "relation query '" + text_ + "': no room '" + room_ +
                                     "' in the map (expected area<A> or the id of a place in an area)");
  out.area = *area;
  const auto byArea = perceivedRoomsByArea(map, scenes);
  const auto found = byArea.find(*area);
  const PerceivedRoom* scene = found == byArea.end() ? nullptr : found->second;
  out.perceivedRoom = scene != nullptr;

  const Target target = resolveTarget(target_, scene ? &scene->scene : nullptr, *area);
  out.targetClass = target.objectClass;
  out.targetObject = target.object;
  LOCI_REQUIRE(k.findObjectClass(target.objectClass) != nullptr,
               "relation query '" + text_ + "': the knowledge has no object-class model for '" + target.objectClass +
                   "' (its presence in a room is unknown)");
  out.presence = map.presence(*area, target.objectClass);

  std::vector<RoomLandmark> landmarks;
  RelationMarginals marginals;
  if (scene) {
    landmarks = RoomLandmarks::perceived(scene->scene, target.objectClass);
    marginals = RoomLandmarks::marginals(*scene, params.scene);
  } else {
    for (const std::string& cls : RoomLandmarks::classesFor(k.relations(), target.objectClass, links_.size())) {
      if (!k.findObjectClass(cls)) {
        out.notes.push_back("landmark class '" + cls + "' has no object-class model (no presence): left out");
        continue;
      }
      RoomLandmark l;
      l.object.id = cls;
      l.objectClass = cls;
      l.presence = map.presence(*area, cls);
      landmarks.push_back(std::move(l));
    }
  }
  std::map<std::string, std::string> classOf;
  for (const RoomLandmark& l : landmarks) classOf[l.object.id] = l.objectClass;
  for (const RelationQueryLink& l : links_)
    LOCI_REQUIRE(knownName(l.name, landmarks, k), "relation query '" + text_ + "': '" + l.name +
                                                      "' is neither an object of area" + std::to_string(*area) +
                                                      "'s scene nor a class the knowledge knows");

  RoomLandmark t;
  t.object.id = target.object.value_or(target.objectClass);
  t.objectClass = target.objectClass;
  t.perceived = target.object.has_value();
  ConfigurationPriorParams cp;
  cp.maxLinks = links_.size();
  const std::string roomId = "area" + std::to_string(*area);
  for (const WeightedChain& c : ConfigurationPrior::chains(t, landmarks, k.relations(), marginals, roomId, cp))
    if (matches(c, links_, classOf)) out.chain += c.weight;
  out.probability = out.presence * out.chain;
  return out;
}

nlohmann::ordered_json RelationAnswer::toJson() const {
  nlohmann::ordered_json j;
  j["query"] = query;
  j["area"] = area;
  j["target_class"] = targetClass;
  j["target_object"] = targetObject ? nlohmann::ordered_json(*targetObject) : nlohmann::ordered_json();
  j["perceived_room"] = perceivedRoom;
  j["presence"] = presence;
  j["chain"] = chain;
  j["p"] = probability;
  j["notes"] = notes;
  return j;
}

void RelationAnswer::print(std::ostream& os) const {
  os << "P(" << query << ") = " << probability << "  (presence of " << targetClass << " in area" << area << " "
     << presence << " x chain " << chain;
  if (targetObject) os << "; the perceived " << *targetObject;
  os << (perceivedRoom ? "; scene marginals" : "; class priors") << ")\n";
  for (const std::string& n : notes) os << "  note: " << n << "\n";
}

}  // namespace loci
