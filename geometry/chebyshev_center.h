// Chebyshev centre of a bounded intersection of half-spaces: the centre of the largest
// ball inside it. Used as the interior point that Qhull's half-space intersection needs.
//
// Linear programme in (x, r):  maximise r  subject to  n_i . x + r <= b_i  (|n_i| = 1),
// solved with NLopt's SLSQP from the feasible start (x0, min_i (b_i - n_i . x0)), with
// COBYLA as a second attempt. The returned radius is recomputed from the returned
// centre (never trusted from the optimiser), so radius > 0 certifies an interior point.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/plane.h"

namespace loci {

struct ChebyshevParams {
  int maxEvaluations = 400;
  double relativeTolerance = 1e-10;
};

struct ChebyshevBall {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0.0;  // <= 0: no interior point was found (empty or flat intersection)
};

// Slack of the tightest half-space at x: min_i (b_i - n_i . x).
double insideRadius(const std::vector<Plane>& planes, const Eigen::Vector3d& x);

// lower/upper: a box known to contain the intersection (bounds the search).
ChebyshevBall chebyshevCenter(const std::vector<Plane>& planes, const Eigen::Vector3d& lower,
                              const Eigen::Vector3d& upper, const ChebyshevParams& params = {});

}  // namespace loci
