// Ground truth of causal support, the reference's eq. (2): SUP(o, o') = 1 if o moves when
// o' is removed from the settled scene, else 0.
//
// For each o' (the table too) the scene is rebuilt without o' and run for `seconds`; o
// moves when its centre of mass travels more than moveThreshold. A baseline run with
// every body present tells which bodies move anyway (a scene is never perfectly at rest
// once rebuilt); those get SUP = 0, since no removal is needed to move them.
#pragma once

#include "physics/functional_relation.h"
#include "physics/table_scene.h"

namespace loci {

struct CausalSupportParams {
  double seconds = 1.0;
  double moveThreshold = 0.01;  // metres
  // Speed, not part of the measurement: a run stops once every body sleeps (then
  // nothing can move again). The tests check it against a run without.
  bool stopWhenAsleep = true;
};

class CausalSupport {
 public:
  using Params = CausalSupportParams;

  explicit CausalSupport(Params p = {}) : params_(p) {}

  TruthMatrix run(const TableScene& scene, const PhysicsWorldParams& world = {}) const;

  // Which bodies move more than moveThreshold in `seconds` when the bodies with
  // present[i] false are left out (those report false).
  std::vector<bool> moved(const TableScene& scene, const std::vector<bool>& present,
                          const PhysicsWorldParams& world) const;

 private:
  Params params_;
};

}  // namespace loci
