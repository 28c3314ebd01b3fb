// The factor graph of the conceptual map for one segmentation, built from the knowledge
// base and the accumulated evidence: the same variables and factors the shipped models
// (models/room_topology.loci, models/object_properties.loci) ground to, with the same
// names, but built directly (no grounding). The map infers on its category graph
// (map/category_graph.h, the leaves summed out) and builds this full graph on demand,
// for export and cross-checks. map/conceptual_map_grounding.h grounds the shipped
// models themselves; the tests check that both give the same graph.
//
// Per area a (named "area<id>") and per place p of a (named "place<id>"; door places
// belong to no area and have no variables):
//   category(a)              states: the knowledge's categories
//   P(p)                     per property P (shape, size, appearance, ...), its values
//   count(k,a)               per object class k, states 0..maxCount (the last: "or more")
// Factors, each with a stable key (its template name and bindings):
//   P_given_category(p)      p(P(p) | category(a)), a the area of p            (cpt)
//   objects(k,a)             Poisson p(count(k,a) | category(a)), tail in the last state
//   connectivity(a,b)        phi(category(a), category(b)) for each door link a < b
//   evidence:P(p)            the product of the observations of P made at p     (unary)
//   evidence:count(k,a)      P(detection reports of k in a | count(k,a))         (unary)
// Evidence unaries are always present (all ones without evidence), so that new evidence
// is a setFactor, not a change of structure. They are scaled to a largest entry of 1
// (from the log domain), so a long product of observations does not underflow.
#pragma once

#include <cstddef>
#include <map>
#include <unordered_map>
#include <optional>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"

namespace loci {

struct ConceptualMapGraphParams {
  std::size_t maxCount = 5;  // count states 0..maxCount, as the shipped model's Count domain
};

class ConceptualMapGraph {
 public:
  using Params = ConceptualMapGraphParams;

  static ConceptualMapGraph build(const DefaultKnowledge& k, const MapState& m, Params p = {});

  static std::string areaName(AreaId a) { return "area" + std::to_string(a); }
  static std::string categoryName(AreaId a) { return "category(" + areaName(a) + ")"; }
  static std::string placeName(PlaceId p) { return "place" + std::to_string(p); }
  static std::string propertyName(const std::string& property, PlaceId p) { return property + "(" + placeName(p) + ")"; }
  static std::string countName(const std::string& objectClass, AreaId a) {
    return "count(" + objectClass + "," + areaName(a) + ")";
  }

  // The evidence as the map state gives it now. Per place of area a with observations
  // of the property: their product, scaled to a largest entry of 1 (all zero when
  // impossible); places without observations are not listed (their unary is all ones).
  static std::map<PlaceId, std::vector<double>> placeEvidence(const DefaultKnowledge& k, const MapState& m, AreaId a,
                                                              std::size_t property);
  // The unary on v (place p's property variable) from placeEvidence's answer.
  static Factor placeEvidenceFactor(const std::map<PlaceId, std::vector<double>>& evidence, PlaceId p, VarId v,
                                    std::size_t numValues);
  static Factor detectionEvidence(const DefaultKnowledge& k, const MapState& m, AreaId a, std::size_t objectClass,
                                  VarId v, std::size_t maxCount);

  const FactorGraph& graph() const { return graph_; }
  // Replaces factor i (same scope): new evidence.
  void setFactor(std::size_t i, const Factor& f) { graph_.setFactor(i, f); }
  const std::vector<std::string>& factorKeys() const { return keys_; }
  std::optional<std::size_t> factorIndex(const std::string& key) const;
  const std::vector<AreaId>& areas() const { return areas_; }  // sorted
  bool hasArea(AreaId a) const { return slot_.count(a) > 0; }
  const Params& params() const { return params_; }

  VarId categoryVar(AreaId a) const { return at(a).category; }
  // Place p's property variable and its evidence factor (p must be a place of an area).
  VarId propertyVar(PlaceId p, std::size_t property) const { return atPlace(p).properties.at(property); }
  std::size_t propertyEvidenceFactor(PlaceId p, std::size_t property) const {
    return atPlace(p).propertyEvidence.at(property);
  }
  VarId countVar(AreaId a, std::size_t objectClass) const { return at(a).counts.at(objectClass); }
  std::size_t detectionFactor(AreaId a, std::size_t objectClass) const { return at(a).detections.at(objectClass); }
  // The connectivity factors, as (a, b, factor index).
  struct Link {
    AreaId a = 0, b = 0;
    std::size_t factor = 0;
  };
  const std::vector<Link>& links() const { return links_; }

 private:
  struct AreaSlot {
    VarId category = 0;
    std::vector<VarId> counts;
    std::vector<std::size_t> detections;
  };
  struct PlaceSlot {
    std::vector<VarId> properties;
    std::vector<std::size_t> propertyEvidence;
  };
  const AreaSlot& at(AreaId a) const;
  const PlaceSlot& atPlace(PlaceId p) const;
  std::size_t add(Factor f, std::string key);

  Params params_;
  FactorGraph graph_;
  std::vector<std::string> keys_;
  std::unordered_map<std::string, std::size_t> byKey_;
  std::vector<AreaId> areas_;
  std::map<AreaId, AreaSlot> slot_;
  std::map<PlaceId, PlaceSlot> placeSlot_;
  std::vector<Link> links_;
};

}  // namespace loci
