// The attention vector sum (AVS) of Regier and Carlson, in 3-D: how a landmark, seen
// from a target point, is oriented towards it, with attention focused where the
// landmark comes closest. Over the landmark L (a body's volume or a set of surface
// polygons):
//
//   f   = the point of L nearest the target t (the attentional focus)
//   s   = lambda * max(|t - f|, minWidth)   (the beam widens with distance)
//   AVS = integral_L a(p) (t - p) dp / integral_L a(p) dp,   a(p) = exp(-|p - f| / s)
//
// i.e. the attention-weighted mean vector from the landmark to the target (metres);
// the zero vector for an empty landmark. The integrals are sums over simplices
// (tetrahedra from each part's centroid to its boundary triangles; fans of triangles),
// each bisected at its longest edge while that edge exceeds refinement * (s + distance
// of the piece to f) and minPiece: fine near the focus, coarse where the attention has
// faded, so a 1 m table costs a few hundred pieces.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "geometry/world_shape.h"

namespace loci {

struct AttentionParams {
  double lambda = 1.0;
  double minWidth = 0.01;    // metres: the beam of a target touching the landmark
  double refinement = 0.25;  // piece size relative to the attention width plus distance
  double minPiece = 0.002;   // metres: pieces are never split below this
};

// Over the volume of the shape's parts. Throws InvalidArgument for non-positive
// parameters.
Eigen::Vector3d attentionVectorSum(const WorldShape& landmark, const Eigen::Vector3d& target,
                                   const AttentionParams& params = {});
// Over planar convex polygons (vertices in order), e.g. contact patches.
Eigen::Vector3d attentionVectorSum(const std::vector<std::vector<Eigen::Vector3d>>& polygons,
                                   const Eigen::Vector3d& target, const AttentionParams& params = {});

}  // namespace loci
