#include "geometry/convex_polytope.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "engine/base/error.h"
#include "geometry/qhull_runner.h"

namespace loci {

bool ConvexPolytope::spansVolume(const std::vector<Eigen::Vector3d>& points, double relTol) {
  if (points.size() < 4) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    if (!p.allFinite()) return false;
    mean += p;
  }
  mean /= static_cast<double>(points.size());
  // Singular values of the centred point matrix are the square roots of the eigenvalues
  // of its 3 x 3 scatter matrix (cheaper than an SVD of the n x 3 matrix).
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0);  // ascending
  return ev(2) > 0.0 && std::sqrt(ev(0)) > relTol * std::sqrt(ev(2));
}

ConvexPolytope ConvexPolytope::hullOf(const std::vector<Eigen::Vector3d>& points) {
  if (!spansVolume(points)) throw InvalidArgument("convex hull: fewer than 4 points or all points coplanar");
  std::vector<double> coords;
  coords.reserve(points.size() * 3);
  for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});

  const QhullResult hull = qhullHull(coords, "Qt");
  if (!hull.ok) throw InvalidArgument("convex hull: Qhull failed (degenerate input)");
  ConvexPolytope out;
  out.vertices_ = hull.vertices;
  for (const auto& f : hull.facets) {
    out.planes_.push_back(Plane{f.normal, -f.offset});
    if (f.vertices.size() == 3) out.triangles_.push_back({f.vertices[0], f.vertices[1], f.vertices[2]});
  }
  if (out.vertices_.size() < 4 || out.triangles_.size() < 4)
    throw InvalidArgument("convex hull: degenerate result");

  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& v : out.vertices_) c += v;
  c /= static_cast<double>(out.vertices_.size());
  double vol = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const auto& t : out.triangles_) {
    const double vt = std::abs((t[0] - c).dot((t[1] - c).cross(t[2] - c))) / 6.0;
    vol += vt;
    moment += vt * (c + t[0] + t[1] + t[2]) / 4.0;
  }
  if (!(vol > 0.0)) throw InvalidArgument("convex hull: zero volume");
  out.volume_ = vol;
  out.centroid_ = moment / vol;
  out.lower_ = out.upper_ = out.vertices_.front();
  for (const auto& v : out.vertices_) {
    out.lower_ = out.lower_.cwiseMin(v);
    out.upper_ = out.upper_.cwiseMax(v);
  }
  return out;
}

bool ConvexPolytope::contains(const Eigen::Vector3d& p, double tol) const {
  return std::all_of(planes_.begin(), planes_.end(), [&](const Plane& h) { return h.distance(p) <= tol; });
}

PointQuery ConvexPolytope::query(const Eigen::Vector3d& p) const {
  // Largest plane distance: <= 0 iff p is inside; then it is minus the depth.
  double worst = -std::numeric_limits<double>::infinity();
  const Plane* nearest = &planes_.front();
  for (const auto& h : planes_) {
    const double d = h.distance(p);
    if (d > worst) {
      worst = d;
      nearest = &h;
    }
  }
  PointQuery q;
  if (worst <= 0.0) {
    q.signedDistance = worst;
    q.direction = nearest->normal;
    return q;
  }
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d closest = p;
  for (const auto& t : triangles_) {
    const Eigen::Vector3d c = closestPointOnTriangle(p, t[0], t[1], t[2]);
    const double d = (p - c).squaredNorm();
    if (d < best) {
      best = d;
      closest = c;
    }
  }
  q.signedDistance = std::sqrt(best);
  // The nearest facet plane is a valid direction when p is (numerically) on the boundary.
  q.direction = q.signedDistance > 1e-12 ? Eigen::Vector3d((p - closest) / q.signedDistance) : nearest->normal;
  return q;
}

ConvexPolytope ConvexPolytope::translated(const Eigen::Vector3d& t) const {
  ConvexPolytope out = *this;
  for (auto& v : out.vertices_) v += t;
  for (auto& h : out.planes_) h.offset += h.normal.dot(t);
  for (auto& tri : out.triangles_)
    for (auto& v : tri) v += t;
  out.centroid_ += t;
  out.lower_ += t;
  out.upper_ += t;
  return out;
}

void ConvexPolytope::print(std::ostream& os) const {
  os << "ConvexPolytope(" << vertices_.size() << " vertices, " << planes_.size() << " facets, volume "
     << volume_ << ", centroid [" << centroid_.x() << ", " << centroid_.y() << ", " << centroid_.z() << "])";
}

bool ConvexPolytope::equals(const ConvexPolytope& other, double tol) const {
  if (std::abs(volume_ - other.volume_) > tol || (centroid_ - other.centroid_).norm() > tol) return false;
  if (vertices_.size() != other.vertices_.size()) return false;
  for (const auto& v : vertices_) {
    const bool found = std::any_of(other.vertices_.begin(), other.vertices_.end(),
                                   [&](const Eigen::Vector3d& w) { return (v - w).norm() <= tol; });
    if (!found) return false;
  }
  return true;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double sum = va + vb + vc;
  if (!(sum > 0.0)) return a;  // degenerate (zero-area) triangle: any vertex is as good
  return a + ab * (vb / sum) + ac * (vc / sum);
}

}  // namespace loci
