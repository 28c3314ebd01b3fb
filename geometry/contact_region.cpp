#include "geometry/contact_region.h"

#include <algorithm>
#include <vector>

#include <Eigen/Geometry>

namespace loci {

ContactRegion contactRegion(const WorldShape& supported, const WorldShape& support, double gap,
                            const Eigen::Vector3d& up, const ContactParams& params) {
  ContactRegion region;
  const Eigen::Vector3d u = up.normalized();
  // Any unit vector not parallel to u gives the first in-plane axis.
  const Eigen::Vector3d seed = std::abs(u.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  region.e1 = (seed - seed.dot(u) * u).normalized();
  region.e2 = u.cross(region.e1);

  const double delta = std::max(gap, 0.0) + params.tolerance;
  std::vector<Eigen::Vector2d> points;
  for (const auto& a : supported.parts()) {
    for (const auto& b : support.parts()) {
      const Eigen::Vector3d lower = a.lower().cwiseMax((b.lower().array() - delta).matrix());
      const Eigen::Vector3d upper = a.upper().cwiseMin((b.upper().array() + delta).matrix());
      if (!((lower.array() < upper.array()).all())) continue;
      std::vector<Plane> planes = a.planes();
      for (const auto& h : b.planes()) planes.push_back(h.dilated(delta));
      for (const auto& v : intersectionVertices(planes, lower, upper, params.intersection))
        points.push_back(region.project(v));
    }
  }
  if (!points.empty()) region.polygon = ConvexPolygon::hullOf(points);
  return region;
}

}  // namespace loci
