#include "kb/map_segmenter.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace loci {

namespace {

// Connected components of the places with door == wantDoor, over edges among them.
std::vector<std::vector<PlaceId>> components(const InstanceKnowledge& k, bool wantDoor) {
  std::vector<std::vector<PlaceId>> out;
  std::set<PlaceId> seen;
  for (const Place& p : k.places()) {
    if (p.door != wantDoor || seen.count(p.id)) continue;
    std::vector<PlaceId> comp;
    std::vector<PlaceId> stack{p.id};
    seen.insert(p.id);
    while (!stack.empty()) {
      const PlaceId cur = stack.back();
      stack.pop_back();
      comp.push_back(cur);
      for (PlaceId n : k.neighbours(cur))
        if (k.place(n).door == wantDoor && seen.insert(n).second) stack.push_back(n);
    }
    std::sort(comp.begin(), comp.end());
    out.push_back(std::move(comp));
  }
  // places() is by id, so components come out ordered by their smallest place.
  return out;
}

}  // namespace

MapSegmenter::Result MapSegmenter::segment(const InstanceKnowledge& k, const MapSegmentation& previous,
                                           AreaId& nextId) {
  const auto comps = components(k, false);
  // overlap[(old id, component index)]
  std::map<std::pair<AreaId, std::size_t>, std::size_t> overlap;
  for (std::size_t c = 0; c < comps.size(); ++c)
    for (PlaceId p : comps[c])
      if (const auto old = previous.areaOf(p)) ++overlap[{*old, c}];
  std::vector<std::tuple<std::size_t, AreaId, std::size_t>> cand;  // (overlap, old, comp)
  for (const auto& [key, n] : overlap) cand.emplace_back(n, key.first, key.second);
  std::sort(cand.begin(), cand.end(), [&](const auto& x, const auto& y) {
    if (std::get<0>(x) != std::get<0>(y)) return std::get<0>(x) > std::get<0>(y);
    if (std::get<1>(x) != std::get<1>(y)) return std::get<1>(x) < std::get<1>(y);
    return comps[std::get<2>(x)].front() < comps[std::get<2>(y)].front();
  });
  std::vector<std::optional<AreaId>> idOf(comps.size());
  std::set<AreaId> given;
  for (const auto& [n, old, c] : cand)
    if (!idOf[c] && !given.count(old)) {
      idOf[c] = old;
      given.insert(old);
    }
  MapChange ch;
  for (std::size_t c = 0; c < comps.size(); ++c)
    if (!idOf[c]) {
      idOf[c] = nextId++;
      ch.created.push_back(*idOf[c]);
    }

  std::vector<MapArea> areas;
  std::map<PlaceId, AreaId> areaOf;
  for (std::size_t c = 0; c < comps.size(); ++c) {
    areas.push_back(MapArea{*idOf[c], comps[c]});
    for (PlaceId p : comps[c]) areaOf[p] = *idOf[c];
  }

  // Doorways: clusters of door places and the areas around them.
  std::map<std::pair<AreaId, AreaId>, std::set<PlaceId>> linkDoors;
  for (const auto& cluster : components(k, true)) {
    std::set<AreaId> around;
    for (PlaceId d : cluster)
      for (PlaceId n : k.neighbours(d)) {
        const auto it = areaOf.find(n);
        if (it != areaOf.end()) around.insert(it->second);
      }
    for (auto i = around.begin(); i != around.end(); ++i)
      for (auto j = std::next(i); j != around.end(); ++j) linkDoors[{*i, *j}].insert(cluster.begin(), cluster.end());
  }
  std::vector<AreaLink> links;
  for (const auto& [ab, doors] : linkDoors) links.push_back(AreaLink{ab.first, ab.second, {doors.begin(), doors.end()}});

  MapSegmentation seg(std::move(areas), std::move(links));

  // Change report against the previous segmentation.
  std::map<AreaId, std::set<std::size_t>> compsOfOld;
  std::map<std::size_t, std::set<AreaId>> oldsOfComp;
  for (const auto& [key, n] : overlap) {
    compsOfOld[key.first].insert(key.second);
    oldsOfComp[key.second].insert(key.first);
  }
  for (const MapArea& a : previous.areas())
    if (!seg.findArea(a.id)) ch.removed.push_back(a.id);
  for (const auto& [c, olds] : oldsOfComp)
    if (olds.size() > 1) ch.merged.push_back(AreaMerge{*idOf[c], {olds.begin(), olds.end()}});
  for (const auto& [old, cs] : compsOfOld)
    if (cs.size() > 1) {
      AreaSplit s{old, {}};
      for (std::size_t c : cs) s.into.push_back(*idOf[c]);
      std::sort(s.into.begin(), s.into.end());
      ch.split.push_back(std::move(s));
    }
  std::sort(ch.merged.begin(), ch.merged.end(), [](const AreaMerge& x, const AreaMerge& y) { return x.into < y.into; });
  for (const MapArea& a : seg.areas())
    if (const MapArea* before = previous.findArea(a.id); before && before->places != a.places)
      ch.placesChanged.push_back(a.id);
  std::set<std::pair<AreaId, AreaId>> oldLinks, newLinks;
  for (const auto& l : previous.links()) oldLinks.insert({l.a, l.b});
  for (const auto& l : seg.links()) newLinks.insert({l.a, l.b});
  std::set_difference(newLinks.begin(), newLinks.end(), oldLinks.begin(), oldLinks.end(),
                      std::back_inserter(ch.linksAdded));
  std::set_difference(oldLinks.begin(), oldLinks.end(), newLinks.begin(), newLinks.end(),
                      std::back_inserter(ch.linksRemoved));
  return Result{std::move(seg), std::move(ch)};
}

}  // namespace loci
