#include "kb/instance/map_segmentation.h"

#include <algorithm>
#include <ostream>
#include <set>
#include <tuple>
#include <string>

#include "engine/base/error.h"

namespace loci {

void MapArea::print(std::ostream& os) const {
  os << "area " << id << " {";
  for (std::size_t i = 0; i < places.size(); ++i) os << (i ? ", " : "") << places[i];
  os << "}";
}

void AreaLink::print(std::ostream& os) const {
  os << "door " << a << " - " << b << " via {";
  for (std::size_t i = 0; i < doorPlaces.size(); ++i) os << (i ? ", " : "") << doorPlaces[i];
  os << "}";
}

MapSegmentation::MapSegmentation(std::vector<MapArea> areas, std::vector<AreaLink> links)
    : areas_(std::move(areas)), links_(std::move(links)) {
  std::sort(areas_.begin(), areas_.end(), [](const MapArea& x, const MapArea& y) { return x.id < y.id; });
  for (std::size_t i = 1; i < areas_.size(); ++i)
    LOCI_REQUIRE(areas_[i - 1].id != areas_[i].id, "area " + std::to_string(areas_[i].id) + " given twice");
  for (auto& a : areas_) {
    std::sort(a.places.begin(), a.places.end());
    for (PlaceId p : a.places)
      LOCI_REQUIRE(areaOfPlace_.emplace(p, a.id).second, "place " + std::to_string(p) + " is in two areas");
  }
  for (auto& l : links_) {
    if (l.a > l.b) std::swap(l.a, l.b);
    LOCI_REQUIRE(l.a != l.b && findArea(l.a) && findArea(l.b), "a door must join two existing areas");
    std::sort(l.doorPlaces.begin(), l.doorPlaces.end());
  }
  std::sort(links_.begin(), links_.end(),
            [](const AreaLink& x, const AreaLink& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
}

const MapArea* MapSegmentation::findArea(AreaId id) const {
  const auto it = std::lower_bound(areas_.begin(), areas_.end(), id,
                                   [](const MapArea& a, AreaId v) { return a.id < v; });
  return it != areas_.end() && it->id == id ? &*it : nullptr;
}

const MapArea& MapSegmentation::area(AreaId id) const {
  const MapArea* a = findArea(id);
  if (!a) throw InvalidArgument("no area " + std::to_string(id));
  return *a;
}

std::optional<AreaId> MapSegmentation::areaOf(PlaceId p) const {
  const auto it = areaOfPlace_.find(p);
  if (it == areaOfPlace_.end()) return std::nullopt;
  return it->second;
}

std::vector<AreaId> MapSegmentation::neighbours(AreaId id) const {
  std::vector<AreaId> out;
  for (const auto& l : links_) {
    if (l.a == id) out.push_back(l.b);
    if (l.b == id) out.push_back(l.a);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void MapSegmentation::addPlace(AreaId area, PlaceId p) {
  const auto it = std::lower_bound(areas_.begin(), areas_.end(), area,
                                   [](const MapArea& a, AreaId v) { return a.id < v; });
  LOCI_REQUIRE(it != areas_.end() && it->id == area, "no area " + std::to_string(area));
  LOCI_REQUIRE(areaOfPlace_.emplace(p, area).second, "place " + std::to_string(p) + " is already in an area");
  it->places.insert(std::upper_bound(it->places.begin(), it->places.end(), p), p);
}

void MapSegmentation::addArea(MapArea a) {
  LOCI_REQUIRE(!findArea(a.id), "area " + std::to_string(a.id) + " exists");
  std::sort(a.places.begin(), a.places.end());
  for (PlaceId p : a.places)
    LOCI_REQUIRE(!areaOfPlace_.count(p), "place " + std::to_string(p) + " is already in an area");
  for (PlaceId p : a.places) areaOfPlace_.emplace(p, a.id);
  const auto it = std::lower_bound(areas_.begin(), areas_.end(), a.id,
                                   [](const MapArea& x, AreaId v) { return x.id < v; });
  areas_.insert(it, std::move(a));
}

bool MapSegmentation::hasLink(AreaId a, AreaId b) const {
  const auto it = std::lower_bound(links_.begin(), links_.end(), std::make_pair(a, b),
                                   [](const AreaLink& l, const auto& v) { return std::tie(l.a, l.b) < std::tie(v.first, v.second); });
  return it != links_.end() && it->a == a && it->b == b;
}

void MapSegmentation::replaceRegion(const std::vector<AreaId>& gone, std::vector<MapArea> areas,
                                    const std::vector<std::pair<AreaId, AreaId>>& dropped, std::vector<AreaLink> links) {
  auto byId = [](const MapArea& x, AreaId v) { return x.id < v; };
  for (AreaId id : gone) {
    const auto it = std::lower_bound(areas_.begin(), areas_.end(), id, byId);
    LOCI_REQUIRE(it != areas_.end() && it->id == id, "no area " + std::to_string(id));
    for (PlaceId p : it->places) areaOfPlace_.erase(p);
    areas_.erase(it);
  }
  for (MapArea& a : areas) {
    std::sort(a.places.begin(), a.places.end());
    for (PlaceId p : a.places)
      LOCI_REQUIRE(areaOfPlace_.emplace(p, a.id).second, "place " + std::to_string(p) + " is in two areas");
    const auto it = std::lower_bound(areas_.begin(), areas_.end(), a.id, byId);
    LOCI_REQUIRE(it == areas_.end() || it->id != a.id, "area " + std::to_string(a.id) + " given twice");
    areas_.insert(it, std::move(a));
  }
  const std::set<std::pair<AreaId, AreaId>> drop(dropped.begin(), dropped.end());
  links_.erase(std::remove_if(links_.begin(), links_.end(), [&](const AreaLink& l) { return drop.count({l.a, l.b}) > 0; }),
               links_.end());
  for (AreaLink& l : links) {
    LOCI_REQUIRE(l.a < l.b && findArea(l.a) && findArea(l.b), "a door must join two existing areas");
    std::sort(l.doorPlaces.begin(), l.doorPlaces.end());
    const auto it = std::lower_bound(links_.begin(), links_.end(), l, [](const AreaLink& x, const AreaLink& y) {
      return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    });
    if (it != links_.end() && it->a == l.a && it->b == l.b) *it = std::move(l);
    else links_.insert(it, std::move(l));
  }
}

void MapSegmentation::print(std::ostream& os) const {
  for (const auto& a : areas_) {
    a.print(os);
    os << "\n";
  }
  for (const auto& l : links_) {
    l.print(os);
    os << "\n";
  }
}

bool MapSegmentation::equals(const MapSegmentation& other) const {
  if (areas_.size() != other.areas_.size() || links_.size() != other.links_.size()) return false;
  for (std::size_t i = 0; i < areas_.size(); ++i)
    if (!areas_[i].equals(other.areas_[i])) return false;
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (!links_[i].equals(other.links_[i])) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const MapSegmentation& s) {
  s.print(os);
  return os;
}

}  // namespace loci
