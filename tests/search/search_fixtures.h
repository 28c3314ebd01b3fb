// Small rooms, objects and brute-force helpers for the object-search tests.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/base/seeded_random.h"
#include "geometry/geometry_spec.h"
#include "search/cell_density.h"
#include "search/search_configuration.h"
#include "search/view_cone.h"

namespace loci::testing {

inline ChainObject object(const std::string& id, const GeometrySpec& g,
                          RoomPlacement placement = RoomPlacement::anywhere()) {
  ChainObject o;
  o.id = id;
  o.geometry = g;
  o.placement = placement;
  return o;
}

inline Pose poseAt(const Eigen::Vector3d& p) {
  Pose pose;
  pose.position = p;
  return pose;
}

inline ChainObject located(ChainObject o, const Eigen::Vector3d& at) {
  o.pose = poseAt(at);
  o.located = true;
  return o;
}

// An open box (floor and four walls, 1 cm plates) of outer size s x s x h, its frame at
// the centre of its bottom face.
inline GeometrySpec openBox(double s, double h, double t = 0.01) {
  return GeometrySpec::compound({boxCorners({s, s, t}, {0, 0, t / 2}),
                                 boxCorners({t, s, h - t}, {(s - t) / 2, 0, t + (h - t) / 2}),
                                 boxCorners({t, s, h - t}, {-(s - t) / 2, 0, t + (h - t) / 2}),
                                 boxCorners({s - 2 * t, t, h - t}, {0, (s - t) / 2, t + (h - t) / 2}),
                                 boxCorners({s - 2 * t, t, h - t}, {0, -(s - t) / 2, t + (h - t) / 2})});
}

// A random density on the grid: each cell 0 with probability `zeros`, else uniform.
inline CellDensity randomDensity(const DensityGrid& g, std::uint64_t seed, double zeros = 0.3) {
  SeededRandom rng(seed);
  std::vector<double> v(g.size());
  for (double& x : v) x = rng.uniform() < zeros ? 0.0 : rng.uniform();
  return CellDensity(g, std::move(v)).normalisedTo(1.0);
}

// Views at random positions inside [lo, hi], random pan and tilt.
inline std::vector<ViewCone> randomViews(std::size_t n, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                         std::uint64_t seed, double maxRange = 1.5) {
  SeededRandom rng(seed);
  std::vector<ViewCone> out;
  for (std::size_t i = 0; i < n; ++i) {
    ViewCone c;
    for (int a = 0; a < 3; ++a) c.position[a] = lo[a] + rng.uniform() * (hi[a] - lo[a]);
    c.pan = 2 * M_PI * rng.uniform();
    c.tilt = -0.8 + 1.0 * rng.uniform();
    c.minRange = 0.1;
    c.maxRange = maxRange;
    out.push_back(c);
  }
  return out;
}

// The cells a view covers, by testing every cell centre of the grid.
inline std::vector<bool> bruteCover(const ViewCone& v, const DensityGrid& g) {
  std::vector<bool> out(g.size());
  for (std::size_t c = 0; c < g.size(); ++c) out[c] = v.covers(g.cellCentre(c));
  return out;
}

}  // namespace loci::testing
