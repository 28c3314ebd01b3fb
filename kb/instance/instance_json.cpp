#include "kb/instance/instance_json.h"

#include <cmath>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "kb/instance/observation_likelihood.h"

namespace loci {

using json_access::Json;
using json_access::Node;

namespace {

PropertyObservation readObservation(const Node& o, const std::set<PlaceId>& places, const DefaultKnowledge* k) {
  o.allowKeys({"place", "property", "distribution", "label", "confidence"});
  PropertyObservation ob;
  const Node place = o["place"];
  ob.place = place.id();
  if (!places.count(ob.place)) place.fail("unknown place " + std::to_string(ob.place));
  const Node property = o["property"];
  ob.property = property.string();
  const std::optional<Node> dist = o.find("distribution");
  const std::optional<Node> label = o.find("label");
  if (dist.has_value() == label.has_value()) o.fail("give either 'distribution' or 'label'");
  if (dist) {
    ob.form = PropertyObservation::Form::Distribution;
    if (const auto c = o.find("confidence")) c->fail("only a label has a confidence");
    for (const auto& [name, v] : dist->members()) ob.distribution.emplace_back(name, v.probability());
  } else {
    ob.form = PropertyObservation::Form::Label;
    ob.label = label->string();
    ob.confidence = o["confidence"].probability();
  }
  if (k) {
    const PropertyModel* pm = k->findProperty(ob.property);
    if (!pm) property.fail("unknown property '" + ob.property + "'");
    if (label && !pm->valueIndex(ob.label)) label->fail("property '" + ob.property + "' has no value '" + ob.label + "'");
    if (dist)
      for (const auto& [name, v] : dist->members())
        if (!pm->valueIndex(name)) v.fail("property '" + ob.property + "' has no value '" + name + "'");
    try {
      observationLikelihood(ob, *pm);
    } catch (const InvalidArgument& e) {
      (label ? o : *dist).fail(e.what());
    }
  } else if (dist) {
    double total = 0;
    for (const auto& [name, v] : ob.distribution) total += v;
    if (ob.distribution.empty() || std::abs(total - 1) > 1e-3)
      dist->fail("probabilities sum to " + std::to_string(total) + ", not 1");
  }
  return ob;
}

ObjectDetection readDetection(const Node& o, const std::set<PlaceId>& places, const DefaultKnowledge* k) {
  o.allowKeys({"place", "class", "count", "present"});
  ObjectDetection d;
  const Node place = o["place"];
  d.place = place.id();
  if (!places.count(d.place)) place.fail("unknown place " + std::to_string(d.place));
  const Node cls = o["class"];
  d.objectClass = cls.string();
  if (k && !k->findObjectClass(d.objectClass)) cls.fail("unknown object class '" + d.objectClass + "'");
  const std::optional<Node> c = o.find("count");
  const std::optional<Node> pr = o.find("present");
  if (c.has_value() == pr.has_value()) o.fail("give either 'count' or 'present'");
  if (c) {
    d.form = ObjectDetection::Form::Count;
    d.count = c->count();
  } else {
    d.form = ObjectDetection::Form::Presence;
    d.present = pr->boolean();
  }
  return d;
}

}  // namespace

std::vector<std::pair<PlaceId, PlaceId>> readPlaceEdges(const Node& doc, const std::function<bool(PlaceId)>& known) {
  std::vector<std::pair<PlaceId, PlaceId>> out;
  const std::optional<Node> edges = doc.find("edges");
  if (!edges) return out;
  for (const Node& e : edges->elements()) {
    if (!e.json().is_array() || e.json().size() != 2) e.fail("an edge is a pair of place ids [a, b]");
    const std::vector<Node> ends = e.elements();
    const PlaceId a = ends[0].id(), b = ends[1].id();
    if (!known(a)) ends[0].fail("unknown place " + std::to_string(a));
    if (!known(b)) ends[1].fail("unknown place " + std::to_string(b));
    if (a == b) e.fail("an edge needs two different places");
    out.emplace_back(a, b);
  }
  return out;
}

std::vector<InstanceUpdate> readInstanceUpdates(const Json& j, const DefaultKnowledge* k) {
  return readInstanceUpdates(j, k, nullptr);
}

std::vector<InstanceUpdate> readInstanceUpdates(const Json& j, const DefaultKnowledge* k, const InstanceKnowledge* known) {
  const Node doc(j);
  doc.allowKeys({"places", "edges", "doors", "observations", "detections"});
  std::vector<InstanceUpdate> out;
  std::set<PlaceId> places;
  if (known)
    for (const Place& pl : known->places()) places.insert(pl.id);
  // A continuation of a known instance may leave "places" out.
  const std::optional<Node> ps = known ? doc.find("places") : std::optional<Node>(doc["places"]);
  for (const Node& p : ps ? ps->elements() : std::vector<Node>{}) {
    p.allowKeys({"id", "x", "y", "door"});
    Place pl;
    const Node id = p["id"];
    pl.id = id.id();
    if (!places.insert(pl.id).second)
      id.fail("place " + std::to_string(pl.id) + (known && known->hasPlace(pl.id) ? " exists already" : " given twice"));
    pl.x = p["x"].number();
    pl.y = p["y"].number();
    if (const auto d = p.find("door")) pl.door = d->boolean();
    out.emplace_back(AddPlace{pl, std::nullopt});
  }
  for (const auto& [a, b] : readPlaceEdges(doc, [&](PlaceId id) { return places.count(id) > 0; }))
    out.emplace_back(AddEdge{a, b});
  // Door marks on known places: a door place that turns out not to be one, or the reverse.
  if (const auto ds = doc.find("doors"))
    for (const Node& d : ds->elements()) {
      d.allowKeys({"place", "door"});
      const Node place = d["place"];
      const PlaceId id = place.id();
      if (!places.count(id)) place.fail("unknown place " + std::to_string(id));
      out.emplace_back(MarkDoor{id, d["door"].boolean()});
    }
  if (const auto os = doc.find("observations"))
    for (const Node& o : os->elements()) out.emplace_back(ObserveProperty{readObservation(o, places, k)});
  if (const auto ds = doc.find("detections"))
    for (const Node& d : ds->elements()) out.emplace_back(DetectObject{readDetection(d, places, k)});
  return out;
}

std::vector<InstanceUpdate> readInstanceFile(const std::string& path, const DefaultKnowledge* k) {
  const Json j = readJsonFile(path, "instance file");
  return readInstanceUpdates(j, k);
}

InstanceKnowledge instanceFromUpdates(const std::vector<InstanceUpdate>& updates) {
  InstanceKnowledge k;
  for (const auto& u : updates) u.applyTo(k);
  return k;
}

nlohmann::ordered_json instanceToJson(const InstanceKnowledge& k) {
  nlohmann::ordered_json j;
  j["places"] = nlohmann::ordered_json::array();
  for (const Place& p : k.places()) {
    nlohmann::ordered_json o;
    o["id"] = p.id;
    o["x"] = p.x;
    o["y"] = p.y;
    if (p.door) o["door"] = true;
    j["places"].push_back(o);
  }
  j["edges"] = nlohmann::ordered_json::array();
  for (const auto& [a, b] : k.edges()) j["edges"].push_back({a, b});
  j["observations"] = nlohmann::ordered_json::array();
  for (const auto& ob : k.observations()) {
    nlohmann::ordered_json o;
    o["place"] = ob.place;
    o["property"] = ob.property;
    if (ob.form == PropertyObservation::Form::Label) {
      o["label"] = ob.label;
      o["confidence"] = ob.confidence;
    } else {
      nlohmann::ordered_json d = nlohmann::ordered_json::object();
      for (const auto& [name, v] : ob.distribution) d[name] = v;
      o["distribution"] = d;
    }
    j["observations"].push_back(o);
  }
  j["detections"] = nlohmann::ordered_json::array();
  for (const auto& d : k.detections()) {
    nlohmann::ordered_json o;
    o["place"] = d.place;
    o["class"] = d.objectClass;
    if (d.form == ObjectDetection::Form::Count) o["count"] = d.count;
    else o["present"] = d.present;
    j["detections"].push_back(o);
  }
  return j;
}

}  // namespace loci
