#include "search/map_rooms.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>

#include "engine/base/error.h"
#include "geometry/world_shape.h"

namespace loci {
namespace {

using PlaceGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                         boost::property<boost::edge_weight_t, double>>;

// Shortest paths over the travelled edges, straight lines between places.
class PlacePaths {
 public:
  explicit PlacePaths(const InstanceKnowledge& k) : graph_(k.numPlaces()) {
    for (const Place& p : k.places()) index_[p.id] = index_.size();
    for (const auto& [a, b] : k.edges()) {
      const Place &pa = k.place(a), &pb = k.place(b);
      boost::add_edge(index_.at(a), index_.at(b), std::hypot(pa.x - pb.x, pa.y - pb.y), graph_);
    }
  }
  double distance(PlaceId from, PlaceId to) const {
    std::vector<double> d(boost::num_vertices(graph_));
    boost::dijkstra_shortest_paths(graph_, index_.at(from), boost::distance_map(d.data()));
    const double out = d[index_.at(to)];
    LOCI_REQUIRE(out < std::numeric_limits<double>::max(), "MapRooms: no travelled path from place " +
                                                               std::to_string(from) + " to place " + std::to_string(to));
    return out;
  }

 private:
  PlaceGraph graph_;
  std::map<PlaceId, std::size_t> index_;
};

SearchRegion areaRegion(const std::string& id, const InstanceKnowledge& k, const MapArea& a, const Scene* scene,
                        const MapRoomsParams& params) {
  Eigen::Vector3d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0.0);
  Eigen::Vector3d hi(-lo.x(), -lo.y(), params.ceiling);
  for (PlaceId p : a.places) {
    lo.x() = std::min(lo.x(), k.place(p).x - params.margin);
    lo.y() = std::min(lo.y(), k.place(p).y - params.margin);
    hi.x() = std::max(hi.x(), k.place(p).x + params.margin);
    hi.y() = std::max(hi.y(), k.place(p).y + params.margin);
  }
  std::vector<SearchObstacle> obstacles;
  if (scene)
    for (const SceneObject& o : scene->objects) {
      if (!o.hasShape()) continue;
      const WorldShape shape = WorldShape::place(*o.geometry, *o.pose);
      lo = lo.cwiseMin(shape.lower());
      hi = hi.cwiseMax(shape.upper());
      obstacles.push_back(SearchObstacle::of(o.id, shape, o.geometry->type == GeometryType::Compound));
    }
  return SearchRegion(id, lo, hi, std::move(obstacles));
}

}  // namespace

MapRooms::MapRooms(const ConceptualMap& map, const std::map<AreaId, Scene>& scenes, Params params) {
  LOCI_REQUIRE(params.margin >= 0 && params.ceiling > 0 && params.placeholderWidth > 0 && params.placeholderDepth > 0,
               "MapRooms: the margin must be >= 0 and the sizes > 0");
  const InstanceKnowledge& k = map.state().instance();
  const MapSegmentation& seg = map.state().segmentation();
  for (const auto& [area, scene] : scenes)
    LOCI_REQUIRE(seg.findArea(area) != nullptr, "MapRooms: a scene for unknown area " + std::to_string(area));
  const PlacePaths paths(k);
  std::vector<PlaceId> entries;
  for (const MapArea& a : seg.areas()) {
    SearchRoom r{"area" + std::to_string(a.id), a.id, std::nullopt, SearchRegion::room("-", 1, 1, 1), {}, {}};
    const auto s = scenes.find(a.id);
    r.region = areaRegion(r.id, k, a, s == scenes.end() ? nullptr : &s->second, params);
    entries.push_back(MapRooms::entryPlace(k, a));
    r.entry = Eigen::Vector2d(k.place(entries.back()).x, k.place(entries.back()).y);
    r.categoryBelief = map.categoryBelief(a.id);
    rooms_.push_back(std::move(r));
  }
  for (const AreaLink& l : seg.links()) {
    const std::size_t a = *findArea(l.a), b = *findArea(l.b);
    travel_.push_back({a, b, paths.distance(entries[a], entries[b])});
  }
  if (!params.placeholders) return;
  for (const Frontier& f : findFrontiers(map.state())) {
    const std::size_t n = *findArea(f.neighbour);
    SearchRoom r{"placeholder" + std::to_string(f.doors.front()), std::nullopt, f,
                 SearchRegion::room("placeholder" + std::to_string(f.doors.front()), params.placeholderWidth,
                                    params.placeholderDepth, params.ceiling),
                 Eigen::Vector2d(params.placeholderWidth / 2, params.placeholderDepth / 2),
                 placeholderCategoryBelief(map.knowledge(), rooms_[n].categoryBelief)};
    travel_.push_back({n, rooms_.size(), paths.distance(entries[n], f.doors.front()) + params.placeholderDepth / 2});
    rooms_.push_back(std::move(r));
  }
}

std::optional<std::size_t> MapRooms::find(const std::string& id) const {
  for (std::size_t r = 0; r < rooms_.size(); ++r)
    if (rooms_[r].id == id) return r;
  return std::nullopt;
}

std::optional<std::size_t> MapRooms::findArea(AreaId area) const {
  for (std::size_t r = 0; r < rooms_.size(); ++r)
    if (rooms_[r].area == area) return r;
  return std::nullopt;
}

std::optional<AreaId> MapRooms::resolveArea(const ConceptualMap& map, const std::string& name) {
  const MapSegmentation& seg = map.state().segmentation();
  const auto number = [](const std::string& s) -> std::optional<std::uint32_t> {
    if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return std::nullopt;
    return static_cast<std::uint32_t>(std::stoul(s));
  };
  if (name.rfind("area", 0) == 0) {
    const auto a = number(name.substr(4));
    if (a && seg.findArea(*a)) return *a;
    return std::nullopt;
  }
  if (const auto p = number(name)) return seg.areaOf(*p);
  return std::nullopt;
}

PlaceId MapRooms::nearestPlace(const InstanceKnowledge& k, const MapArea& a, const Eigen::Vector2d& point) {
  LOCI_REQUIRE(!a.places.empty(), "MapRooms: area" + std::to_string(a.id) + " has no places");
  PlaceId best = a.places.front();
  double bestD = std::numeric_limits<double>::infinity();
  for (PlaceId p : a.places) {  // sorted, so ties keep the smaller id
    const double d = (Eigen::Vector2d(k.place(p).x, k.place(p).y) - point).norm();
    if (d < bestD) bestD = d, best = p;
  }
  return best;
}

PlaceId MapRooms::entryPlace(const InstanceKnowledge& k, const MapArea& a) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (PlaceId p : a.places) mean += Eigen::Vector2d(k.place(p).x, k.place(p).y);
  return nearestPlace(k, a, mean / static_cast<double>(std::max<std::size_t>(a.places.size(), 1)));
}

}  // namespace loci
