#include "kb/instance/map_region_segmenter.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "kb/instance/map_segmenter.h"

namespace loci {

namespace {

bool isDoor(const InstanceKnowledge& k, PlaceId p) { return k.place(p).door; }

// The connected cluster of places with door == wantDoor holding `start`, sorted.
std::vector<PlaceId> cluster(const InstanceKnowledge& k, PlaceId start, bool wantDoor,
                             std::unordered_set<PlaceId>& seen) {
  std::vector<PlaceId> out, stack{start};
  seen.insert(start);
  while (!stack.empty()) {
    const PlaceId cur = stack.back();
    stack.pop_back();
    out.push_back(cur);
    for (PlaceId n : k.neighbours(cur))
      if (isDoor(k, n) == wantDoor && seen.insert(n).second) stack.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::optional<MapChange> MapRegionSegmenter::resegment(const InstanceKnowledge& k, MapSegmentation& seg,
                                                       AreaId& nextId, const std::vector<PlaceId>& changed,
                                                       const std::vector<PlaceId>& formerNeighbours) {
  // The places next to the change, and the old areas they were in.
  std::set<PlaceId> touch(formerNeighbours.begin(), formerNeighbours.end());
  for (PlaceId p : changed) {
    touch.insert(p);
    if (k.hasPlace(p))
      for (PlaceId n : k.neighbours(p)) touch.insert(n);
  }
  std::set<AreaId> oldAreas;
  for (PlaceId p : touch)
    if (const auto a = seg.areaOf(p)) oldAreas.insert(*a);
  // The region: their places and the changed non-door places, as they are now.
  std::set<PlaceId> region;
  for (AreaId a : oldAreas)
    for (PlaceId p : seg.area(a).places) region.insert(p);
  for (PlaceId p : changed) region.insert(p);
  for (auto it = region.begin(); it != region.end();)
    it = k.hasPlace(*it) && !isDoor(k, *it) ? std::next(it) : region.erase(it);

  // Components of the region, in order of their smallest place; one reaching beyond the
  // region means the change was not local after all.
  std::vector<std::vector<PlaceId>> comps;
  std::unordered_set<PlaceId> seen;
  for (PlaceId p : region) {
    if (seen.count(p)) continue;
    comps.push_back(cluster(k, p, false, seen));
    for (PlaceId q : comps.back())
      if (!region.count(q)) return std::nullopt;
  }
  // Doorways next to the region or holding a changed place, and the areas around them.
  std::set<PlaceId> doorSeeds;
  for (PlaceId p : touch)
    if (k.hasPlace(p) && isDoor(k, p)) doorSeeds.insert(p);
  for (PlaceId p : region)
    for (PlaceId n : k.neighbours(p))
      if (isDoor(k, n)) doorSeeds.insert(n);
  std::vector<std::vector<PlaceId>> doorways;
  std::unordered_set<PlaceId> seenDoors;
  for (PlaceId d : doorSeeds)
    if (!seenDoors.count(d)) doorways.push_back(cluster(k, d, true, seenDoors));
  const AreaId idsBefore = nextId;
  MapSegmenter::Ids assigned = MapSegmenter::assignIds(comps, seg, nextId);
  std::unordered_map<PlaceId, AreaId> newArea;
  for (std::size_t c = 0; c < comps.size(); ++c)
    for (PlaceId p : comps[c]) newArea.emplace(p, assigned.ids[c]);
  std::map<std::pair<AreaId, AreaId>, std::set<PlaceId>> linkDoors;
  for (const auto& doorway : doorways) {
    std::set<AreaId> around;
    for (PlaceId d : doorway)
      for (PlaceId n : k.neighbours(d)) {
        if (isDoor(k, n)) continue;
        if (const auto it = newArea.find(n); it != newArea.end()) around.insert(it->second);
        else if (const auto a = seg.areaOf(n); a && !oldAreas.count(*a)) around.insert(*a);
        else {
          nextId = idsBefore;  // a non-door place in no area: not local
          return std::nullopt;
        }
      }
    for (auto i = around.begin(); i != around.end(); ++i)
      for (auto j = std::next(i); j != around.end(); ++j) linkDoors[{*i, *j}].insert(doorway.begin(), doorway.end());
  }

  // Old links through the region or those doorways go; the others stay (and take in
  // the doorways' places when the same two areas are joined through them too).
  std::unordered_set<PlaceId> redone(changed.begin(), changed.end());
  for (const auto& doorway : doorways) redone.insert(doorway.begin(), doorway.end());
  // A link between two areas outside the region keeps its other doorways' places.
  std::vector<std::pair<AreaId, AreaId>> dropped;
  for (const AreaLink& l : seg.links()) {
    const bool inRegion = oldAreas.count(l.a) || oldAreas.count(l.b);
    const bool throughRedone =
        std::any_of(l.doorPlaces.begin(), l.doorPlaces.end(), [&](PlaceId d) { return redone.count(d) > 0; });
    if (inRegion || throughRedone) dropped.emplace_back(l.a, l.b);
    if (inRegion) continue;
    std::vector<PlaceId> kept;
    for (PlaceId d : l.doorPlaces)
      if (!redone.count(d)) kept.push_back(d);
    if (kept.empty()) continue;
    if (const auto it = linkDoors.find({l.a, l.b}); it != linkDoors.end()) it->second.insert(kept.begin(), kept.end());
    else if (throughRedone) linkDoors[{l.a, l.b}].insert(kept.begin(), kept.end());
  }
  std::vector<AreaLink> links;
  for (const auto& [ab, doors] : linkDoors) links.push_back(AreaLink{ab.first, ab.second, {doors.begin(), doors.end()}});

  // The change, in the order MapSegmenter::segment reports it.
  MapChange ch = std::move(assigned.change);
  std::map<AreaId, std::vector<PlaceId>> before;
  for (AreaId a : oldAreas) before.emplace(a, seg.area(a).places);
  std::vector<MapArea> areas;
  for (std::size_t c = 0; c < comps.size(); ++c) areas.push_back(MapArea{assigned.ids[c], comps[c]});
  std::sort(areas.begin(), areas.end(), [](const MapArea& x, const MapArea& y) { return x.id < y.id; });
  for (AreaId a : oldAreas)
    if (std::none_of(areas.begin(), areas.end(), [&](const MapArea& m) { return m.id == a; })) ch.removed.push_back(a);
  for (const MapArea& m : areas)
    if (const auto it = before.find(m.id); it != before.end() && it->second != m.places) ch.placesChanged.push_back(m.id);
  std::set<std::pair<AreaId, AreaId>> oldPairs(dropped.begin(), dropped.end()), newPairs;
  for (const AreaLink& l : links)
    if (!oldPairs.count({l.a, l.b}) && !seg.hasLink(l.a, l.b)) ch.linksAdded.emplace_back(l.a, l.b);
  for (const AreaLink& l : links) newPairs.insert({l.a, l.b});
  for (const auto& ab : oldPairs)
    if (!newPairs.count(ab)) ch.linksRemoved.push_back(ab);
  seg.replaceRegion({oldAreas.begin(), oldAreas.end()}, std::move(areas), dropped, std::move(links));
  return ch;
}

}  // namespace loci
