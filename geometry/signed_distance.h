// Signed distance between two convex polytopes: the separation when they are apart,
// minus the penetration depth (the length of the shortest translation that separates
// them) when they overlap.
//
// Method: the Minkowski difference M = A - B = hull{a_i - b_j} (Qhull). A and B overlap
// iff the origin lies in M, and translating A by t moves M by t, so
//   sd(A, B) = signed distance of the origin to M
// exactly, in both regimes (see ConvexPolytope::query). This is chosen over GJK/EPA
// because it is exact, has no iteration or termination tolerance, reuses the tested
// hull code, and the O(|A||B|) point set is small for object-sized polytopes; it also
// lets a caller translate A over a grid by querying -t against one fixed M.
//
// normal: unit direction from B towards A (the direction in which A should move to
// increase the distance); for touching or overlapping bodies, the contact normal.
#pragma once

#include <Eigen/Core>

#include "geometry/convex_polytope.h"

namespace loci {

struct SignedDistance {
  double distance = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

ConvexPolytope minkowskiDifference(const ConvexPolytope& a, const ConvexPolytope& b);

// From a precomputed M = A - B, the signed distance of A translated by t to B.
SignedDistance signedDistanceFromDifference(const ConvexPolytope& difference, const Eigen::Vector3d& t);

SignedDistance signedDistance(const ConvexPolytope& a, const ConvexPolytope& b);

}  // namespace loci
