// A convex polygon in a plane (2-D coordinates): the convex hull of a point set by
// Andrew's monotone chain, possibly degenerate (a point or a segment). Used for the
// support polygon of a contact: the hull of all contact points seen from above.
#pragma once

#include <ostream>
#include <vector>

#include <Eigen/Core>

namespace loci {

class ConvexPolygon {
 public:
  ConvexPolygon() = default;  // empty
  static ConvexPolygon hullOf(std::vector<Eigen::Vector2d> points, double mergeTol = 1e-12);

  bool empty() const { return vertices_.empty(); }
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }  // counter-clockwise
  double area() const;
  // Distance from p to the polygon: > 0 outside, minus the distance to the boundary
  // inside; for a point or segment polygon, the plain distance (never negative).
  double signedDistance(const Eigen::Vector2d& p) const;

  void print(std::ostream& os) const;
  bool equals(const ConvexPolygon& other, double tol = 1e-9) const;

 private:
  std::vector<Eigen::Vector2d> vertices_;
};

}  // namespace loci
