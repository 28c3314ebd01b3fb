#include "kb/instance/instance_json.h"

#include <cmath>
#include <fstream>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "engine/base/json_access.h"
#include "kb/instance/observation_likelihood.h"

namespace loci {

using namespace json_access;

namespace {

PropertyObservation readObservation(const Json& o, const std::string& p, const std::set<PlaceId>& places,
                                    const DefaultKnowledge* k) {
  allowKeys(o, p, {"place", "property", "distribution", "label", "confidence"});
  PropertyObservation ob;
  ob.place = id(member(o, p, "place"), at(p, "place"));
  if (!places.count(ob.place)) throw DataError(at(p, "place"), "unknown place " + std::to_string(ob.place));
  ob.property = string(member(o, p, "property"), at(p, "property"));
  const Json* dist = optionalMember(o, "distribution");
  const Json* label = optionalMember(o, "label");
  if ((dist != nullptr) == (label != nullptr)) throw DataError(p, "give either 'distribution' or 'label'");
  if (dist) {
    ob.form = PropertyObservation::Form::Distribution;
    requireObject(*dist, at(p, "distribution"));
    if (optionalMember(o, "confidence")) throw DataError(at(p, "confidence"), "only a label has a confidence");
    for (const auto& [name, v] : dist->items())
      ob.distribution.emplace_back(name, probability(v, at(at(p, "distribution"), name)));
  } else {
    ob.form = PropertyObservation::Form::Label;
    ob.label = string(*label, at(p, "label"));
    ob.confidence = probability(member(o, p, "confidence"), at(p, "confidence"));
  }
  if (k) {
    const PropertyModel* pm = k->findProperty(ob.property);
    if (!pm) throw DataError(at(p, "property"), "unknown property '" + ob.property + "'");
    if (ob.form == PropertyObservation::Form::Label && !pm->valueIndex(ob.label))
      throw DataError(at(p, "label"), "property '" + ob.property + "' has no value '" + ob.label + "'");
    for (const auto& [name, v] : ob.distribution)
      if (!pm->valueIndex(name))
        throw DataError(at(at(p, "distribution"), name), "property '" + ob.property + "' has no value '" + name + "'");
    try {
      observationLikelihood(ob, *pm);
    } catch (const InvalidArgument& e) {
      throw DataError(ob.form == PropertyObservation::Form::Label ? p : at(p, "distribution"), e.what());
    }
  } else if (ob.form == PropertyObservation::Form::Distribution) {
    double total = 0;
    for (const auto& [name, v] : ob.distribution) total += v;
    if (ob.distribution.empty() || std::abs(total - 1) > 1e-3)
      throw DataError(at(p, "distribution"), "probabilities sum to " + std::to_string(total) + ", not 1");
  }
  return ob;
}

ObjectDetection readDetection(const Json& o, const std::string& p, const std::set<PlaceId>& places,
                              const DefaultKnowledge* k) {
  allowKeys(o, p, {"place", "class", "count", "present"});
  ObjectDetection d;
  d.place = id(member(o, p, "place"), at(p, "place"));
  if (!places.count(d.place)) throw DataError(at(p, "place"), "unknown place " + std::to_string(d.place));
  d.objectClass = string(member(o, p, "class"), at(p, "class"));
  if (k && !k->findObjectClass(d.objectClass))
    throw DataError(at(p, "class"), "unknown object class '" + d.objectClass + "'");
  const Json* c = optionalMember(o, "count");
  const Json* pr = optionalMember(o, "present");
  if ((c != nullptr) == (pr != nullptr)) throw DataError(p, "give either 'count' or 'present'");
  if (c) {
    d.form = ObjectDetection::Form::Count;
    d.count = count(*c, at(p, "count"));
  } else {
    d.form = ObjectDetection::Form::Presence;
    d.present = boolean(*pr, at(p, "present"));
  }
  return d;
}

}  // namespace

std::vector<InstanceUpdate> readInstanceUpdates(const Json& j, const DefaultKnowledge* k) {
  return readInstanceUpdates(j, k, nullptr);
}

std::vector<InstanceUpdate> readInstanceUpdates(const Json& j, const DefaultKnowledge* k, const InstanceKnowledge* known) {
  allowKeys(j, "", {"places", "edges", "observations", "detections"});
  std::vector<InstanceUpdate> out;
  std::set<PlaceId> places;
  if (known)
    for (const Place& pl : known->places()) places.insert(pl.id);
  static const Json none = Json::array();
  // A continuation of a known instance may leave "places" out.
  const Json& ps = known && !optionalMember(j, "places") ? none : member(j, "", "places");
  requireArray(ps, "/places");
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const std::string p = at("/places", i);
    allowKeys(ps[i], p, {"id", "x", "y", "door"});
    Place pl;
    pl.id = id(member(ps[i], p, "id"), at(p, "id"));
    if (!places.insert(pl.id).second)
      throw DataError(at(p, "id"), "place " + std::to_string(pl.id) + (known && known->hasPlace(pl.id) ? " exists already" : " given twice"));
    pl.x = number(member(ps[i], p, "x"), at(p, "x"));
    pl.y = number(member(ps[i], p, "y"), at(p, "y"));
    if (const Json* d = optionalMember(ps[i], "door")) pl.door = boolean(*d, at(p, "door"));
    out.emplace_back(AddPlace{pl, std::nullopt});
  }
  for (const auto& [a, b] : placeEdges(j, [&](PlaceId id) { return places.count(id) > 0; })) out.emplace_back(AddEdge{a, b});
  if (const Json* os = optionalMember(j, "observations")) {
    requireArray(*os, "/observations");
    for (std::size_t i = 0; i < os->size(); ++i)
      out.emplace_back(ObserveProperty{readObservation((*os)[i], at("/observations", i), places, k)});
  }
  if (const Json* ds = optionalMember(j, "detections")) {
    requireArray(*ds, "/detections");
    for (std::size_t i = 0; i < ds->size(); ++i)
      out.emplace_back(DetectObject{readDetection((*ds)[i], at("/detections", i), places, k)});
  }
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
