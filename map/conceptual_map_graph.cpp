#include "map/conceptual_map_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "map/area_model_tables.h"

namespace loci {
namespace {

// exp(l - max l): a likelihood scaled to a largest entry of 1 (all ones without evidence,
// whose log-likelihood is all zeros).
std::vector<double> scaledFromLog(const std::vector<double>& log) {
  double mx = -std::numeric_limits<double>::infinity();
  for (double l : log) mx = std::max(mx, l);
  // Impossible evidence stays all zero, for BP to refuse (InconsistentEvidence).
  std::vector<double> out(log.size(), 0.0);
  if (log.empty()) return out;
  if (mx == -std::numeric_limits<double>::infinity()) return out;
  for (std::size_t i = 0; i < log.size(); ++i) out[i] = std::exp(log[i] - mx);
  return out;
}

}  // namespace

const ConceptualMapGraph::AreaSlot& ConceptualMapGraph::at(AreaId a) const {
  auto it = slot_.find(a);
  if (it == slot_.end()) throw InvalidArgument("conceptual map: no area " + std::to_string(a));
  return it->second;
}

const ConceptualMapGraph::PlaceSlot& ConceptualMapGraph::atPlace(PlaceId p) const {
  auto it = placeSlot_.find(p);
  if (it == placeSlot_.end()) throw InvalidArgument("conceptual map: no place " + std::to_string(p) + " in an area");
  return it->second;
}

std::optional<std::size_t> ConceptualMapGraph::factorIndex(const std::string& key) const {
  auto it = byKey_.find(key);
  if (it == byKey_.end()) return std::nullopt;
  return it->second;
}

std::size_t ConceptualMapGraph::add(Factor f, std::string key) {
  const std::size_t i = graph_.addFactor(std::move(f));
  byKey_.emplace(key, i);
  keys_.push_back(std::move(key));
  return i;
}

std::map<PlaceId, std::vector<double>> ConceptualMapGraph::placeEvidence(const DefaultKnowledge& k, const MapState& m,
                                                                         AreaId a, std::size_t property) {
  const PropertyModel& pm = k.properties().at(property);
  // MapState lists the area's observations place by place: group them per place.
  std::map<PlaceId, AreaPropertyEvidence> byPlace;
  for (PlaceFactor& f : m.propertyEvidence(a, pm).factors) byPlace[f.place].factors.push_back(std::move(f));
  std::map<PlaceId, std::vector<double>> out;
  for (const auto& [p, ev] : byPlace) out.emplace(p, scaledFromLog(ev.logLikelihood(pm.numValues())));
  return out;
}

Factor ConceptualMapGraph::placeEvidenceFactor(const std::map<PlaceId, std::vector<double>>& evidence, PlaceId p,
                                               VarId v, std::size_t numValues) {
  const auto it = evidence.find(p);
  if (it == evidence.end()) return Factor::constant({v}, {numValues}, 1.0);
  return Factor({v}, {numValues}, it->second);
}

Factor ConceptualMapGraph::detectionEvidence(const DefaultKnowledge& k, const MapState& m, AreaId a,
                                             std::size_t objectClass, VarId v, std::size_t maxCount) {
  const ObjectClassModel& oc = k.objectClasses().at(objectClass);
  const AreaObjectEvidence ev = m.objectEvidence(a, oc.name());
  if (ev.empty()) return Factor::constant({v}, {maxCount + 1}, 1.0);
  return Factor({v}, {maxCount + 1}, scaledFromLog(ev.logLikelihood(k.detector(oc.name()), maxCount)));
}

ConceptualMapGraph ConceptualMapGraph::build(const DefaultKnowledge& k, const MapState& m, Params p) {
  ConceptualMapGraph out;
  out.params_ = p;
  const std::size_t nc = k.numCategories();
  const std::size_t counts = p.maxCount + 1;
  std::vector<std::string> countStates;
  for (std::size_t n = 0; n < counts; ++n) countStates.push_back(std::to_string(n));

  const AreaModelTables tables(k, p.maxCount);

  for (const MapArea& area : m.segmentation().areas()) {
    const AreaId a = area.id;
    AreaSlot s;
    const std::string an = areaName(a);
    s.category = out.graph_.addVariable(Variable(categoryName(a), k.categories()));
    for (std::size_t pi = 0; pi < k.properties().size(); ++pi) {
      const PropertyModel& pm = k.properties()[pi];
      const auto evidence = placeEvidence(k, m, a, pi);
      for (PlaceId place : area.places) {
        PlaceSlot& ps = out.placeSlot_[place];
        const std::string var = propertyName(pm.name(), place);
        const VarId v = out.graph_.addVariable(Variable(var, pm.values()));
        ps.properties.push_back(v);
        out.add(Factor({s.category, v}, {nc, pm.numValues()}, tables.property[pi]),
                pm.name() + "_given_category(" + placeName(place) + ")");
        ps.propertyEvidence.push_back(
            out.add(placeEvidenceFactor(evidence, place, v, pm.numValues()), "evidence:" + var));
      }
    }
    for (std::size_t ci = 0; ci < k.objectClasses().size(); ++ci) {
      const ObjectClassModel& oc = k.objectClasses()[ci];
      const VarId v = out.graph_.addVariable(Variable(countName(oc.name(), a), countStates));
      s.counts.push_back(v);
      out.add(Factor({s.category, v}, {nc, counts}, tables.count[ci]), "objects(" + oc.name() + "," + an + ")");
      s.detections.push_back(
          out.add(detectionEvidence(k, m, a, ci, v, p.maxCount), "evidence:" + countName(oc.name(), a)));
    }
    out.areas_.push_back(a);
    out.slot_.emplace(a, std::move(s));
  }
  std::sort(out.areas_.begin(), out.areas_.end());
  for (const AreaLink& l : m.segmentation().links()) {
    const VarId ca = out.categoryVar(l.a), cb = out.categoryVar(l.b);
    const std::size_t f = out.add(Factor({ca, cb}, {nc, nc}, tables.connectivity),
                                  "connectivity(" + areaName(l.a) + "," + areaName(l.b) + ")");
    out.links_.push_back({l.a, l.b, f});
  }
  return out;
}

}  // namespace loci
