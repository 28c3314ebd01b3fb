#include "kb/instance/map_segmenter.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

namespace loci {

namespace {

// The place graph indexed once per segmentation: places by id order, adjacency by index.
struct IndexedPlaces {
  std::vector<Place> places;
  std::vector<std::vector<std::size_t>> adjacency;

  explicit IndexedPlaces(const InstanceKnowledge& k) : places(k.places()), adjacency(places.size()) {
    std::unordered_map<PlaceId, std::size_t> index;
    index.reserve(places.size());
    for (std::size_t i = 0; i < places.size(); ++i) index.emplace(places[i].id, i);
    for (std::size_t i = 0; i < places.size(); ++i)
      for (PlaceId n : k.neighbours(places[i].id)) adjacency[i].push_back(index.at(n));
  }

  // Connected components of the places with door == wantDoor, over edges among them,
  // each sorted; they come out ordered by their smallest place (places are by id).
  std::vector<std::vector<PlaceId>> components(bool wantDoor) const {
    std::vector<std::vector<PlaceId>> out;
    std::vector<char> seen(places.size(), 0);
    std::vector<std::size_t> stack;
    for (std::size_t s = 0; s < places.size(); ++s) {
      if (places[s].door != wantDoor || seen[s]) continue;
      std::vector<PlaceId> comp;
      stack.assign(1, s);
      seen[s] = 1;
      while (!stack.empty()) {
        const std::size_t cur = stack.back();
        stack.pop_back();
        comp.push_back(places[cur].id);
        for (std::size_t n : adjacency[cur])
          if (places[n].door == wantDoor && !seen[n]) {
            seen[n] = 1;
            stack.push_back(n);
          }
      }
      std::sort(comp.begin(), comp.end());
      out.push_back(std::move(comp));
    }
    return out;
  }
};

}  // namespace

MapSegmenter::Ids MapSegmenter::assignIds(const std::vector<std::vector<PlaceId>>& comps,
                                          const MapSegmentation& previous, AreaId& nextId) {
  // overlap[(old id, component index)]: counted per component (few old areas each),
  // then gathered in a sorted map for the deterministic order below.
  std::map<std::pair<AreaId, std::size_t>, std::size_t> overlap;
  for (std::size_t c = 0; c < comps.size(); ++c) {
    std::vector<std::pair<AreaId, std::size_t>> counts;  // (old, n), short
    for (PlaceId p : comps[c])
      if (const auto old = previous.areaOf(p)) {
        auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& x) { return x.first == *old; });
        if (it == counts.end()) counts.emplace_back(*old, 1);
        else ++it->second;
      }
    for (const auto& [old, n] : counts) overlap[{old, c}] = n;
  }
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
  Ids out;
  for (std::size_t c = 0; c < comps.size(); ++c) {
    if (!idOf[c]) {
      idOf[c] = nextId++;
      out.change.created.push_back(*idOf[c]);
    }
    out.ids.push_back(*idOf[c]);
  }
  // Merges and splits, from the overlaps.
  std::map<AreaId, std::set<std::size_t>> compsOfOld;
  std::map<std::size_t, std::set<AreaId>> oldsOfComp;
  for (const auto& [key, n] : overlap) {
    compsOfOld[key.first].insert(key.second);
    oldsOfComp[key.second].insert(key.first);
  }
  for (const auto& [c, olds] : oldsOfComp)
    if (olds.size() > 1) out.change.merged.push_back(AreaMerge{out.ids[c], {olds.begin(), olds.end()}});
  for (const auto& [old, cs] : compsOfOld)
    if (cs.size() > 1) {
      AreaSplit s{old, {}};
      for (std::size_t c : cs) s.into.push_back(out.ids[c]);
      std::sort(s.into.begin(), s.into.end());
      out.change.split.push_back(std::move(s));
    }
  std::sort(out.change.merged.begin(), out.change.merged.end(),
            [](const AreaMerge& x, const AreaMerge& y) { return x.into < y.into; });
  return out;
}

MapSegmenter::Result MapSegmenter::segment(const InstanceKnowledge& k, const MapSegmentation& previous,
                                           AreaId& nextId) {
  const IndexedPlaces graph(k);
  const auto comps = graph.components(false);
  Ids assigned = assignIds(comps, previous, nextId);
  const std::vector<AreaId>& ids = assigned.ids;
  MapChange& ch = assigned.change;

  std::vector<MapArea> areas;
  std::unordered_map<PlaceId, AreaId> areaOf;
  areaOf.reserve(k.numPlaces());
  for (std::size_t c = 0; c < comps.size(); ++c) {
    areas.push_back(MapArea{ids[c], comps[c]});
    for (PlaceId p : comps[c]) areaOf[p] = ids[c];
  }

  // Doorways: clusters of door places and the areas around them.
  std::map<std::pair<AreaId, AreaId>, std::set<PlaceId>> linkDoors;
  for (const auto& cluster : graph.components(true)) {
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

  // Change report against the previous segmentation (merges and splits: assignIds).
  for (const MapArea& a : previous.areas())
    if (!seg.findArea(a.id)) ch.removed.push_back(a.id);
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
  return Result{std::move(seg), std::move(assigned.change)};
}

}  // namespace loci
