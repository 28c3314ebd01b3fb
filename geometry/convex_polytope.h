// A bounded convex polytope in 3-D with positive volume, held both as its hull vertices
// and as its facet planes (V- and H-representation), plus a triangulation of its boundary.
//
// Built from any point set with Qhull (option Qt: triangulated facets), so vertices()
// holds only the extreme points. Volume and centroid come from the tetrahedra that join
// an interior point (the vertex mean) to each boundary triangle:
//   V = sum_t |det(a_t - c, b_t - c, d_t - c)| / 6,
//   centroid = sum_t V_t (c + a_t + b_t + d_t) / 4 / V.
// The point query is exact: outside, the distance to the nearest boundary triangle (the
// closest point of a convex body to an outside point lies on its boundary); inside,
// minus the distance to the nearest facet plane (for a convex body the depth of an
// interior point is its distance to the nearest supporting plane).
#pragma once

#include <array>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "geometry/plane.h"

namespace loci {

struct PointQuery {
  double signedDistance = 0.0;  // > 0 outside, < 0 inside (minus the depth)
  // Unit direction from the polytope towards the point: outside, (p - closest)/|.|;
  // inside (or on the boundary), the outward normal of the nearest facet.
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
};

class ConvexPolytope {
 public:
  // Convex hull of the points. Throws InvalidArgument when fewer than 4 points are
  // given or they are (numerically) coplanar, i.e. the hull has no volume.
  static ConvexPolytope hullOf(const std::vector<Eigen::Vector3d>& points);

  // True when the points span 3-D: the smallest singular value of the centred point
  // matrix exceeds relTol times the largest (a 1 m object thinner than 1 um is flat;
  // the margin stays far above rounding noise). Used to reject degenerate input early.
  static bool spansVolume(const std::vector<Eigen::Vector3d>& points, double relTol = 1e-6);

  const std::vector<Eigen::Vector3d>& vertices() const { return vertices_; }
  const std::vector<Plane>& planes() const { return planes_; }
  const std::vector<std::array<Eigen::Vector3d, 3>>& triangles() const { return triangles_; }
  double volume() const { return volume_; }
  const Eigen::Vector3d& centroid() const { return centroid_; }
  const Eigen::Vector3d& lower() const { return lower_; }  // axis-aligned bounding box
  const Eigen::Vector3d& upper() const { return upper_; }

  bool contains(const Eigen::Vector3d& p, double tol = 1e-9) const;
  PointQuery query(const Eigen::Vector3d& p) const;
  ConvexPolytope translated(const Eigen::Vector3d& t) const;

  void print(std::ostream& os) const;
  // Same volume, centroid and vertex set (each vertex matched within tol).
  bool equals(const ConvexPolytope& other, double tol = 1e-9) const;

 private:
  ConvexPolytope() = default;

  std::vector<Eigen::Vector3d> vertices_;
  std::vector<Plane> planes_;
  std::vector<std::array<Eigen::Vector3d, 3>> triangles_;
  double volume_ = 0.0;
  Eigen::Vector3d centroid_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lower_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper_ = Eigen::Vector3d::Zero();
};

// Closest point of triangle (a, b, c) to p (Voronoi-region case analysis).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace loci
