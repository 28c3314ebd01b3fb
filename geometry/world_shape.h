// An object's geometry placed in the world: its convex parts (one for box and convex
// geometry, several for a compound), with the quantities the perceptual models use.
// The parts of a compound are assumed not to overlap (volume and centre of mass add).
#pragma once

#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "geometry/convex_polytope.h"
#include "geometry/signed_distance.h"
#include "geometry/geometry_spec.h"
#include "geometry/pose.h"

namespace loci {

class WorldShape {
 public:
  explicit WorldShape(std::vector<ConvexPolytope> parts);
  static WorldShape place(const GeometrySpec& geometry, const Pose& pose);

  const std::vector<ConvexPolytope>& parts() const { return parts_; }
  double volume() const { return volume_; }
  const Eigen::Vector3d& centreOfMass() const { return centreOfMass_; }  // uniform density
  // Convex hull of all parts: the "interior" a container offers (reference, Sec. II-B).
  const ConvexPolytope& hull() const { return hull_; }
  const Eigen::Vector3d& lower() const { return hull_.lower(); }
  const Eigen::Vector3d& upper() const { return hull_.upper(); }

  WorldShape translated(const Eigen::Vector3d& t) const;

  void print(std::ostream& os) const;
  bool equals(const WorldShape& other, double tol = 1e-9) const;

 private:
  std::vector<ConvexPolytope> parts_;
  ConvexPolytope hull_;
  double volume_ = 0.0;
  Eigen::Vector3d centreOfMass_ = Eigen::Vector3d::Zero();
};

// Signed distance between two shapes (union of parts): the minimum over part pairs,
// with the normal of the minimising pair. Exact for separated shapes; for overlapping
// compounds it is the deepest pairwise penetration.
SignedDistance shapeDistance(const WorldShape& a, const WorldShape& b);

// The signed distance of every pair of parts (a-major), and the smallest of a list.
std::vector<SignedDistance> partDistances(const WorldShape& a, const WorldShape& b);
SignedDistance nearest(const std::vector<SignedDistance>& distances);

// Distance between the axis-aligned bounding boxes (0 when they meet): a cheap lower
// bound of the separation, used to skip pairs that are far apart.
double boundingBoxGap(const WorldShape& a, const WorldShape& b);

// The nearest pair of parts: its index in partDistances' order (a-major) and its signed
// distance, the same as the first minimum of partDistances. Faster for compounds: a pair
// whose bounding boxes are further apart than the nearest so far cannot be nearer and
// is skipped (the box gap bounds the distance of the parts inside from below).
struct NearestParts {
  std::size_t index = 0;
  SignedDistance distance;
};
NearestParts nearestParts(const WorldShape& a, const WorldShape& b);

}  // namespace loci
