#include "kb/instance/map_state.h"

#include <algorithm>
#include <ostream>
#include <set>

#include "engine/base/error.h"
#include "kb/instance/map_region_segmenter.h"
#include "kb/instance/map_segmenter.h"
#include "kb/instance/observation_likelihood.h"

namespace loci {

namespace {

}  // namespace

void MapState::check(const InstanceUpdate& u) const {
  if (!knowledge_) return;
  if (const auto* o = std::get_if<ObserveProperty>(&u.get()))
    observationLikelihood(o->observation, knowledge_->property(o->observation.property));
  if (const auto* d = std::get_if<DetectObject>(&u.get())) knowledge_->objectClass(d->detection.objectClass);
}

MapChange MapState::apply(const InstanceUpdate& u) {
  check(u);
  // The neighbours a removed place or edge had, for the local re-segmentation.
  std::vector<PlaceId> changed, former;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, AddPlace>) changed = {v.place.id};
        else if constexpr (std::is_same_v<T, MarkDoor>) changed = {v.place};
        else if constexpr (std::is_same_v<T, AddEdge> || std::is_same_v<T, RemoveEdge>) changed = {v.a, v.b};
        else if constexpr (std::is_same_v<T, RemovePlace>) {
          changed = {v.place};
          if (instance_.hasPlace(v.place)) former.assign(instance_.neighbours(v.place).begin(), instance_.neighbours(v.place).end());
        }
      },
      u.get());
  u.applyTo(instance_);
  MapChange ch;
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, ObserveProperty>) {
          observationsAt_[v.observation.place].push_back(v.observation);
          if (const auto a = segmentation_.areaOf(v.observation.place)) ch.evidenceChanged.push_back(*a);
        } else if constexpr (std::is_same_v<T, DetectObject>) {
          detectionsAt_[v.detection.place].push_back(v.detection);
          if (const auto a = segmentation_.areaOf(v.detection.place)) ch.evidenceChanged.push_back(*a);
        } else if constexpr (std::is_same_v<T, RemovePlace>) {
          observationsAt_.erase(v.place);
          detectionsAt_.erase(v.place);
        }
      },
      u.get());
  if (u.isTopological()) {
    std::optional<MapChange> local;
    if (params_.resegmentation == MapStateParams::Resegmentation::Incremental) {
      local = localChange(u);
      if (!local) local = MapRegionSegmenter::resegment(instance_, segmentation_, nextId_, changed, former);
    }
    if (local) {
      ch = std::move(*local);
    } else {
      auto r = MapSegmenter::segment(instance_, segmentation_, nextId_);
      segmentation_ = std::move(r.segmentation);
      ch = std::move(r.change);
    }
  }
  return ch;
}

std::optional<MapChange> MapState::localChange(const InstanceUpdate& u) {
  // Called after the update reached the store.
  MapChange ch;
  if (const auto* add = std::get_if<AddPlace>(&u.get())) {
    const Place& p = add->place;
    if (p.door) {
      // One neighbour at most. From a door, p joins that doorway (its door list changes).
      if (add->from && instance_.place(*add->from).door) return std::nullopt;
      return ch;  // a doorway of one place next to at most one area links nothing
    }
    if (!add->from) {
      segmentation_.addArea(MapArea{nextId_, {p.id}});
      ch.created.push_back(nextId_++);
      return ch;
    }
    const auto area = segmentation_.areaOf(*add->from);
    if (!area) return std::nullopt;  // reached from a door: new links to work out
    segmentation_.addPlace(*area, p.id);
    ch.placesChanged.push_back(*area);
    return ch;
  }
  if (const auto* e = std::get_if<AddEdge>(&u.get())) {
    const auto a = segmentation_.areaOf(e->a), b = segmentation_.areaOf(e->b);
    if (a && b && *a == *b) return ch;  // inside one area
  }
  return std::nullopt;
}

MapChange MapState::applyAll(const std::vector<InstanceUpdate>& us) {
  // One segmentation at the end: a batch (e.g. an instance file) gets its ids in one go.
  std::vector<PlaceId> evidencePlaces;
  bool topological = false;
  for (const auto& u : us) {
    check(u);
    u.applyTo(instance_);
    if (const auto* o = std::get_if<ObserveProperty>(&u.get())) {
      observationsAt_[o->observation.place].push_back(o->observation);
      evidencePlaces.push_back(o->observation.place);
    } else if (const auto* d = std::get_if<DetectObject>(&u.get())) {
      detectionsAt_[d->detection.place].push_back(d->detection);
      evidencePlaces.push_back(d->detection.place);
    } else if (const auto* r = std::get_if<RemovePlace>(&u.get())) {
      observationsAt_.erase(r->place);
      detectionsAt_.erase(r->place);
    }
    topological = topological || u.isTopological();
  }
  MapChange total;
  if (topological) {
    auto r = MapSegmenter::segment(instance_, segmentation_, nextId_);
    segmentation_ = std::move(r.segmentation);
    total = std::move(r.change);
  }
  std::set<AreaId> evidence;
  for (PlaceId p : evidencePlaces)
    if (const auto a = segmentation_.areaOf(p)) evidence.insert(*a);
  total.evidenceChanged.assign(evidence.begin(), evidence.end());
  return total;
}

void MapState::print(std::ostream& os) const {
  segmentation_.print(os);
  for (const auto& a : segmentation_.areas()) {
    std::size_t obs = 0, det = 0;
    for (PlaceId p : a.places) {
      if (const auto it = observationsAt_.find(p); it != observationsAt_.end()) obs += it->second.size();
      if (const auto it = detectionsAt_.find(p); it != detectionsAt_.end()) det += it->second.size();
    }
    os << "area " << a.id << ": " << obs << " observations, " << det << " detections\n";
  }
}

AreaPropertyEvidence MapState::propertyEvidence(AreaId area, const PropertyModel& property) const {
  AreaPropertyEvidence e;
  for (PlaceId p : segmentation_.area(area).places) {
    const auto it = observationsAt_.find(p);
    if (it == observationsAt_.end()) continue;
    for (const auto& o : it->second)
      if (o.property == property.name()) e.factors.push_back(PlaceFactor{p, observationLikelihood(o, property)});
  }
  return e;
}

AreaObjectEvidence MapState::objectEvidence(AreaId area, const std::string& objectClass) const {
  AreaObjectEvidence e;
  for (PlaceId p : segmentation_.area(area).places) {
    const auto it = detectionsAt_.find(p);
    if (it == detectionsAt_.end()) continue;
    for (const auto& d : it->second) {
      if (d.objectClass != objectClass) continue;
      if (d.form == ObjectDetection::Form::Count) {
        ++e.countReports;
        e.totalCount += d.count;
      } else {
        e.presenceReports.push_back(d.present);
      }
    }
  }
  return e;
}

std::vector<std::string> MapState::detectedClasses(AreaId area) const {
  std::set<std::string> out;
  for (PlaceId p : segmentation_.area(area).places) {
    const auto it = detectionsAt_.find(p);
    if (it == detectionsAt_.end()) continue;
    for (const auto& d : it->second) out.insert(d.objectClass);
  }
  return {out.begin(), out.end()};
}

}  // namespace loci
