#include "search/search_region.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "geometry/world_shape.h"

namespace loci {

SearchObstacle SearchObstacle::of(std::string id, const WorldShape& shape, bool hollow) {
  SearchObstacle o;
  o.id = std::move(id);
  o.lower = shape.lower();
  o.upper = shape.upper();
  o.hollow = hollow;
  return o;
}

bool SearchObstacle::contains(const Eigen::Vector3d& p) const {
  return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
}

double SearchObstacle::footprintDistance(const Eigen::Vector2d& xy) const {
  const double dx = std::max({lower.x() - xy.x(), 0.0, xy.x() - upper.x()});
  const double dy = std::max({lower.y() - xy.y(), 0.0, xy.y() - upper.y()});
  return std::hypot(dx, dy);
}

SearchRegion::SearchRegion(std::string id, Eigen::Vector3d lower, Eigen::Vector3d upper,
                           std::vector<SearchObstacle> obstacles)
    : id_(std::move(id)), lower_(std::move(lower)), upper_(std::move(upper)), obstacles_(std::move(obstacles)) {
  LOCI_REQUIRE(lower_.allFinite() && upper_.allFinite() && (lower_.array() < upper_.array()).all(),
               "SearchRegion '" + id_ + "': the room box needs lower < upper on every axis");
  for (const auto& o : obstacles_)
    LOCI_REQUIRE(o.lower.allFinite() && o.upper.allFinite() && (o.lower.array() <= o.upper.array()).all(),
                 "SearchRegion '" + id_ + "': obstacle '" + o.id + "' needs lower <= upper");
}

SearchRegion SearchRegion::room(std::string id, double width, double depth, double height,
                                std::vector<SearchObstacle> obstacles) {
  return SearchRegion(std::move(id), Eigen::Vector3d::Zero(), Eigen::Vector3d(width, depth, height),
                      std::move(obstacles));
}

bool SearchRegion::contains(const Eigen::Vector3d& p) const {
  return (p.array() >= lower_.array()).all() && (p.array() <= upper_.array()).all();
}

bool SearchRegion::isFree(const Eigen::Vector3d& p) const {
  if (!contains(p)) return false;
  return std::none_of(obstacles_.begin(), obstacles_.end(),
                      [&](const SearchObstacle& o) { return !o.hollow && o.contains(p); });
}

bool SearchRegion::reachable(const Eigen::Vector2d& xy, double clearance) const {
  if (xy.x() < lower_.x() + clearance || xy.x() > upper_.x() - clearance) return false;
  if (xy.y() < lower_.y() + clearance || xy.y() > upper_.y() - clearance) return false;
  return std::all_of(obstacles_.begin(), obstacles_.end(),
                     [&](const SearchObstacle& o) { return o.footprintDistance(xy) >= clearance; });
}

DensityGrid SearchRegion::grid(double cellSize) const {
  LOCI_REQUIRE(std::isfinite(cellSize) && cellSize > 0, "SearchRegion::grid: the cell size must be > 0");
  DensityGrid g;
  g.lower = lower_;
  g.upper = upper_;
  for (int a = 0; a < 3; ++a)
    g.resolution[a] = static_cast<std::size_t>(std::max(1.0, std::round((upper_[a] - lower_[a]) / cellSize)));
  return g;
}

void SearchRegion::print(std::ostream& os) const {
  os << "SearchRegion(" << id_ << ", [" << lower_.transpose() << "] .. [" << upper_.transpose() << "], "
     << obstacles_.size() << " obstacles)";
}

bool SearchRegion::equals(const SearchRegion& other, double tol) const {
  if (id_ != other.id_ || obstacles_.size() != other.obstacles_.size()) return false;
  if ((lower_ - other.lower_).norm() > tol || (upper_ - other.upper_).norm() > tol) return false;
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const auto& a = obstacles_[i];
    const auto& b = other.obstacles_[i];
    if (a.id != b.id || a.hollow != b.hollow || (a.lower - b.lower).norm() > tol || (a.upper - b.upper).norm() > tol)
      return false;
  }
  return true;
}

}  // namespace loci
