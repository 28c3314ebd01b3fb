#include "geometry/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

ConvexPolygon ConvexPolygon::hullOf(std::vector<Eigen::Vector2d> pts, double mergeTol) {
  ConvexPolygon out;
  for (const auto& p : pts) LOCI_REQUIRE(p.allFinite(), "ConvexPolygon: non-finite point");
  std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end(),
                        [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return (a - b).norm() <= mergeTol; }),
            pts.end());
  if (pts.size() <= 2) {
    out.vertices_ = pts;
    return out;
  }
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {  // lower chain
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper chain
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0.0) --k;
    h[k++] = pts[i];
  }
  h.resize(k - 1);
  out.vertices_ = h;
  return out;
}

double ConvexPolygon::area() const {
  if (vertices_.size() < 3) return 0.0;
  double a = 0.0;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const auto& p = vertices_[i];
    const auto& q = vertices_[(i + 1) % vertices_.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

double ConvexPolygon::signedDistance(const Eigen::Vector2d& p) const {
  LOCI_REQUIRE(!vertices_.empty(), "ConvexPolygon: distance to an empty polygon");
  if (vertices_.size() == 1) return (p - vertices_[0]).norm();
  double edgeDist = std::numeric_limits<double>::infinity();
  bool inside = vertices_.size() >= 3;
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const auto& a = vertices_[i];
    const auto& b = vertices_[(i + 1) % vertices_.size()];
    edgeDist = std::min(edgeDist, segmentDistance(p, a, b));
    if (cross(a, b, p) < 0.0) inside = false;
  }
  return inside ? -edgeDist : edgeDist;
}

void ConvexPolygon::print(std::ostream& os) const {
  os << "ConvexPolygon(" << vertices_.size() << " vertices, area " << area() << ")";
}

bool ConvexPolygon::equals(const ConvexPolygon& other, double tol) const {
  if (vertices_.size() != other.vertices_.size()) return false;
  for (const auto& v : vertices_) {
    const bool found = std::any_of(other.vertices_.begin(), other.vertices_.end(),
                                   [&](const Eigen::Vector2d& w) { return (v - w).norm() <= tol; });
    if (!found) return false;
  }
  return true;
}

}  // namespace loci
