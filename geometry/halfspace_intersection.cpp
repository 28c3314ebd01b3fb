#include "geometry/halfspace_intersection.h"


#include "engine/base/error.h"
#include "geometry/qhull_runner.h"

namespace loci {

std::vector<Eigen::Vector3d> intersectionVertices(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                                                  const Eigen::Vector3d& upper, const IntersectionParams& params) {
  std::vector<Eigen::Vector3d> vertices;
  if (planes.size() < 4) return vertices;
  const ChebyshevBall ball = chebyshevCenter(planes, lower, upper, params.chebyshev);
  if (!(ball.radius > params.minInradius)) return vertices;

  std::vector<double> coords;
  coords.reserve(planes.size() * 4);
  for (const auto& h : planes) coords.insert(coords.end(), {h.normal.x(), h.normal.y(), h.normal.z(), -h.offset});
  const QhullResult dual = qhullHalfspaces(coords, ball.center);
  if (!dual.ok) return vertices;  // numerically flat: no volume
  for (const auto& f : dual.facets) {
    if (!(f.offset < 0.0)) continue;  // a vertex at infinity: cannot happen for a bounded set
    vertices.push_back(ball.center - f.normal / f.offset);
  }
  if (!ConvexPolytope::spansVolume(vertices)) vertices.clear();
  return vertices;
}

std::optional<ConvexPolytope> intersectHalfspaces(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                                                  const Eigen::Vector3d& upper, const IntersectionParams& params) {
  const std::vector<Eigen::Vector3d> vertices = intersectionVertices(planes, lower, upper, params);
  if (vertices.empty()) return std::nullopt;
  try {
    return ConvexPolytope::hullOf(vertices);
  } catch (const InvalidArgument&) {
    return std::nullopt;
  }
}

std::optional<ConvexPolytope> intersect(const ConvexPolytope& a, const ConvexPolytope& b,
                                        const IntersectionParams& params) {
  const Eigen::Vector3d lower = a.lower().cwiseMax(b.lower());
  const Eigen::Vector3d upper = a.upper().cwiseMin(b.upper());
  if (!((lower.array() < upper.array()).all())) return std::nullopt;
  std::vector<Plane> planes = a.planes();
  planes.insert(planes.end(), b.planes().begin(), b.planes().end());
  return intersectHalfspaces(planes, lower, upper, params);
}

double intersectionVolume(const ConvexPolytope& a, const ConvexPolytope& b, const IntersectionParams& params) {
  const auto p = intersect(a, b, params);
  return p ? p->volume() : 0.0;
}

}  // namespace loci
