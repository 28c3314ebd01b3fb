// Ground truth of constraint, the reference's eq. (5):
//
//   CON(o, o') = (1/N) sum_{i=1..N} con_{o,o'}(i),   N = trials (20)
//
// Trial i pushes o with a constant horizontal force, pushFactor times its weight, in a
// random direction. If o escapes the static scene (its centre of mass leaves the table's
// square, drops below the table top, or travels escapeDistance from where it was, which
// takes it clear of the scene's cluster) it is not constrained and con = 0 for every o'.
// Otherwise the scene is reset and pushed again the same way once for every body o'
// that o touched in the first run, with o' removed: con_{o,o'}(i) = 1 when o escapes
// then. A run ends when o escapes, after maxSeconds, or when o has been slower than
// stuckSpeed for stuckSeconds (after the first stuckSeconds).
#pragma once

#include <cstddef>
#include <set>

#include <Eigen/Core>

#include "engine/base/seeded_random.h"
#include "physics/functional_relation.h"
#include "physics/table_scene.h"

namespace loci {

struct ConstraintParams {
  std::size_t trials = 20;
  double pushFactor = 1.0;  // force / weight
  double escapeDistance = 0.3;  // metres
  double maxSeconds = 1.5;
  double stuckSpeed = 0.02;  // m/s
  double stuckSeconds = 0.2;
  // The settled scene starts asleep (WorldSetup::asleep): only o and what it disturbs
  // are simulated. false: every body starts awake (the tests compare the two).
  bool startAsleep = true;
};

struct PushOutcome {
  bool escaped = false;
  std::set<std::size_t> touched;  // scene indices of the bodies o touched
};

class Constraint {
 public:
  using Params = ConstraintParams;

  explicit Constraint(Params p = {}) : params_(p) {}

  // CON(o, o') for every pair with o an object (not the table).
  TruthMatrix run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world = {}) const;

  // One push of o along the horizontal unit direction d, with `removed` left out.
  PushOutcome push(const TableScene& scene, std::size_t o, const Eigen::Vector3d& d, std::optional<std::size_t> removed,
                   const PhysicsWorldParams& world) const;

  // Whether a centre of mass at p has left the table (its square, or below its top).
  static bool offTable(const TableScene& scene, const Eigen::Vector3d& p);

 private:
  Params params_;
};

}  // namespace loci
