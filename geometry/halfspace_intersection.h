// Intersection of half-spaces (and so of convex polytopes) with Qhull's half-space
// intersection (option H). Qhull needs a strictly interior point: the Chebyshev centre.
// Qhull dualises each half-space n . x <= b about that point p to n / (b - n . p), takes
// the hull, and each dual facet (normal m, offset o < 0) is a primal vertex p - m / o.
// The vertices are then hulled once more to get the polytope (volume, facets).
//
// An intersection whose largest inscribed ball is thinner than minInradius is reported
// as empty: it has (numerically) no volume, which is what every caller asks about.
#pragma once

#include <optional>
#include <vector>

#include "geometry/chebyshev_center.h"
#include "geometry/convex_polytope.h"

namespace loci {

struct IntersectionParams {
  double minInradius = 1e-7;  // metres; below this the intersection counts as empty
  ChebyshevParams chebyshev;
};

// lower/upper: a box containing the intersection (any bounded constraint set will do).
std::optional<ConvexPolytope> intersectHalfspaces(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                                                  const Eigen::Vector3d& upper,
                                                  const IntersectionParams& params = {});

// The vertices of the intersection only (one Qhull call less than intersectHalfspaces);
// empty when the intersection is (numerically) empty or flat.
std::vector<Eigen::Vector3d> intersectionVertices(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                                                  const Eigen::Vector3d& upper, const IntersectionParams& params = {});

std::optional<ConvexPolytope> intersect(const ConvexPolytope& a, const ConvexPolytope& b,
                                        const IntersectionParams& params = {});

// Volume of a intersected with b; 0 when they do not overlap.
double intersectionVolume(const ConvexPolytope& a, const ConvexPolytope& b, const IntersectionParams& params = {});

}  // namespace loci
