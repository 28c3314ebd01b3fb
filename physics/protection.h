// Ground truth of protection, the reference's eq. (4):
//
//   PRO(o, o') = (1/N) sum_{i=1..N} pro_{o,o'}(i),   N = trials (20)
//
// In trial i a small sphere is thrown at o: aimed at a point drawn uniformly on o's
// surface, from a direction drawn uniformly over the upper hemisphere, starting outside
// o and o', flying straight (no gravity) at `speed`. Every body but o and o' is
// permeable to it, so only o and o' are in the world, and both are held fixed (the
// sphere's mass is negligible; protection is a property of the static configuration).
// pro_{o,o'}(i) = 1 when the sphere touches o' and does not hit o afterwards. An
// unobstructed throw always hits o, since its line meets o's surface.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "engine/base/seeded_random.h"
#include "physics/functional_relation.h"
#include "physics/table_scene.h"

namespace loci {

struct ProtectionParams {
  std::size_t trials = 20;
  double sphereRadius = 0.01;  // metres
  double speed = 2.0;          // m/s
};

class Protection {
 public:
  using Params = ProtectionParams;

  explicit Protection(Params p = {});

  // PRO(o, o') for every pair with o an object (not the table).
  TruthMatrix run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world = {}) const;

  // One throw at aim point `aim` (on o's surface) along the unit direction -from,
  // starting `reach` + 2 radii from it (reach: the distance from aim to the farthest
  // vertex of o and o'); true when it touches o' and then misses o.
  bool trial(const TableScene& scene, std::size_t o, std::size_t other, const Eigen::Vector3d& aim,
             const Eigen::Vector3d& from, double reach, const PhysicsWorldParams& world) const;

 private:
  Params params_;
  BodyShape ball_;
};

}  // namespace loci
