// A closed half-space {x : normal . x <= offset} with a unit normal; polytopes are
// intersections of these, and their facet planes are stored in this form.
#pragma once

#include <Eigen/Core>

namespace loci {

struct Plane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing out of the half-space
  double offset = 0.0;

  // Signed distance of p to the boundary plane: negative inside, positive outside.
  double distance(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
  // The same half-space grown outward by delta (delta < 0 shrinks it).
  Plane dilated(double delta) const { return Plane{normal, offset + delta}; }
};

}  // namespace loci
