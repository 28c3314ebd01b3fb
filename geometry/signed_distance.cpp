#include "geometry/signed_distance.h"

#include <vector>

namespace loci {

ConvexPolytope minkowskiDifference(const ConvexPolytope& a, const ConvexPolytope& b) {
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(a.vertices().size() * b.vertices().size());
  for (const auto& va : a.vertices())
    for (const auto& vb : b.vertices()) pts.push_back(va - vb);
  return ConvexPolytope::hullOf(pts);
}

SignedDistance signedDistanceFromDifference(const ConvexPolytope& difference, const Eigen::Vector3d& t) {
  // (A + t) - B = M + t contains the origin iff M contains -t.
  const PointQuery q = difference.query(-t);
  // q.direction points from M towards -t; A moves away from B along the opposite.
  return SignedDistance{q.signedDistance, -q.direction};
}

SignedDistance signedDistance(const ConvexPolytope& a, const ConvexPolytope& b) {
  return signedDistanceFromDifference(minkowskiDifference(a, b), Eigen::Vector3d::Zero());
}

}  // namespace loci
