#include "kb/map_state.h"

#include <algorithm>
#include <set>

#include "engine/error.h"
#include "kb/map_segmenter.h"
#include "kb/observation_likelihood.h"

namespace loci {

namespace {

template <class T>
void appendUnique(std::vector<T>& into, const std::vector<T>& from) {
  for (const T& x : from)
    if (std::find(into.begin(), into.end(), x) == into.end()) into.push_back(x);
}

}  // namespace

void MapState::check(const InstanceUpdate& u) const {
  if (!knowledge_) return;
  if (const auto* o = std::get_if<ObserveProperty>(&u.get()))
    observationLikelihood(o->observation, knowledge_->property(o->observation.property));
  if (const auto* d = std::get_if<DetectObject>(&u.get())) knowledge_->objectClass(d->detection.objectClass);
}

MapChange MapState::apply(const InstanceUpdate& u) {
  check(u);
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
    auto r = MapSegmenter::segment(instance_, segmentation_, nextId_);
    segmentation_ = std::move(r.segmentation);
    ch = std::move(r.change);
  }
  return ch;
}

MapChange MapState::applyAll(const std::vector<InstanceUpdate>& us) {
  // Combined by comparing the segmentation before and after; evidence changes collected.
  const MapSegmentation before = segmentation_;
  std::vector<AreaId> evidence;
  bool topological = false;
  for (const auto& u : us) {
    const MapChange c = apply(u);
    appendUnique(evidence, c.evidenceChanged);
    topological = topological || u.isTopological();
  }
  MapChange total;
  if (topological) {
    const MapSegmentation after = segmentation_;
    // The ids are fixed by the single steps; the report diffs `before` and `after`.
    std::set<AreaId> beforeIds, afterIds;
    for (const auto& a : before.areas()) beforeIds.insert(a.id);
    for (const auto& a : after.areas()) afterIds.insert(a.id);
    for (AreaId a : afterIds)
      if (!beforeIds.count(a)) total.created.push_back(a);
    for (AreaId a : beforeIds)
      if (!afterIds.count(a)) total.removed.push_back(a);
    for (const auto& a : after.areas())
      if (const MapArea* b = before.findArea(a.id); b && b->places != a.places) total.placesChanged.push_back(a.id);
    std::map<AreaId, std::set<AreaId>> intoOf, fromOf;  // old -> new, new -> old
    for (const auto& a : before.areas())
      for (PlaceId p : a.places)
        if (const auto n = after.areaOf(p)) {
          intoOf[a.id].insert(*n);
          fromOf[*n].insert(a.id);
        }
    for (const auto& [n, olds] : fromOf)
      if (olds.size() > 1) total.merged.push_back(AreaMerge{n, {olds.begin(), olds.end()}});
    for (const auto& [o, news] : intoOf)
      if (news.size() > 1) total.split.push_back(AreaSplit{o, {news.begin(), news.end()}});
    std::set<std::pair<AreaId, AreaId>> ol, nl;
    for (const auto& l : before.links()) ol.insert({l.a, l.b});
    for (const auto& l : after.links()) nl.insert({l.a, l.b});
    std::set_difference(nl.begin(), nl.end(), ol.begin(), ol.end(), std::back_inserter(total.linksAdded));
    std::set_difference(ol.begin(), ol.end(), nl.begin(), nl.end(), std::back_inserter(total.linksRemoved));
  }
  for (AreaId a : evidence)
    if (segmentation_.findArea(a)) total.evidenceChanged.push_back(a);
  std::sort(total.evidenceChanged.begin(), total.evidenceChanged.end());
  return total;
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
