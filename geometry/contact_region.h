// The contact region between a supported object A and its support B, seen along
// gravity: the support polygon.
//
// The contact zone is the part of A within delta of B, delta = max(gap, 0) + tolerance
// (gap = signed distance of A to B), i.e. for each pair of convex parts the half-space
// intersection  A_i  ∩  {x : n_j . x <= b_j + delta for every facet j of B_k}
// (B_k grown by delta). Growing by the gap makes the zone the place where A comes
// closest to B even when they are apart; the distance term of ON penalises the gap.
// The vertices of all zones are projected onto the plane orthogonal to `up` and the
// support polygon is their 2-D convex hull: a body is statically stable when its centre
// of mass lies above the convex hull of its contacts.
#pragma once

#include <Eigen/Core>

#include "geometry/convex_polygon.h"
#include "geometry/halfspace_intersection.h"
#include "geometry/world_shape.h"

namespace loci {

struct ContactParams {
  double tolerance = 0.005;  // metres of slack beyond the gap (perception noise)
  IntersectionParams intersection;
};

struct ContactRegion {
  ConvexPolygon polygon;  // in the (e1, e2) coordinates; empty if no zone was found
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();

  Eigen::Vector2d project(const Eigen::Vector3d& p) const { return {e1.dot(p), e2.dot(p)}; }
};

ContactRegion contactRegion(const WorldShape& supported, const WorldShape& support, double gap,
                            const Eigen::Vector3d& up, const ContactParams& params = {});

}  // namespace loci
