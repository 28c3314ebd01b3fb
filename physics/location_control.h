// Ground truth of location control, the reference's eq. (3):
//
//   LOC(o, o') = (1/N) sum_{i=1..N} loc_{o,o'}(i),   N = trials (10)
//
// In trial i the mover o' (the table too) is moved kinematically (irresistibly) along a
// straight line in a random direction of the upper hemisphere, `distance` metres in
// `seconds`, with the minimum-jerk profile (Flash and Hogan)
//   x(t) = x0 + distance * d * s(t / T),   s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5,
// and loc_{o,o'}(i) = 1 when o's velocity is within velocityThreshold of the mover's for
// at least `share` of the steps. The scene is rebuilt for every trial.
#pragma once

#include <cstddef>

#include <Eigen/Core>

#include "engine/base/seeded_random.h"
#include "physics/functional_relation.h"
#include "physics/table_scene.h"

namespace loci {

struct LocationControlParams {
  std::size_t trials = 10;
  double distance = 0.15;          // metres
  double seconds = 0.7;
  double velocityThreshold = 0.1;  // m/s (a quarter of the peak speed: contact jitter stays below it)
  double share = 0.9;
  // Speed, not part of the measurement: the scene starts asleep (WorldSetup::asleep;
  // the mover wakes what it touches) and a trial stops once every body's outcome is
  // decided. The tests check both against a trial without them.
  bool startAsleep = true;
  bool stopWhenDecided = true;
};

class LocationControl {
 public:
  using Params = LocationControlParams;

  explicit LocationControl(Params p = {}) : params_(p) {}

  TruthMatrix run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world = {}) const;

  // One trial: mover moved along the unit direction d; per body, whether it followed.
  std::vector<bool> trial(const TableScene& scene, std::size_t mover, const Eigen::Vector3d& d,
                          const PhysicsWorldParams& world) const;

  // s(tau) and ds/dtau of the minimum-jerk profile (tau clamped to [0, 1]).
  static double minimumJerk(double tau);
  static double minimumJerkRate(double tau);

 private:
  Params params_;
};

// A direction uniform over the upper unit hemisphere (z >= 0).
Eigen::Vector3d upperHemisphereDirection(SeededRandom& rng);

}  // namespace loci
