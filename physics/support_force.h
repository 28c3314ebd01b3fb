// Ground truth of supporting force, the reference's eq. (1):
//
//   FOR(o, o') = sum_{c in C(o,o')} max(0, f_c . -g^) / sum_{o'' != o} sum_{c in C(o,o'')} max(0, f_c . -g^)
//
// C(o, o') the contact points between o and o', f_c the force of contact c on o
// (normal and friction), g^ the direction of gravity: the share of the upward contact
// force on o that o' provides. Measured on the settled scene rebuilt in a fresh world:
// warmupSteps let the solver's impulses build up, then the forces of averageSteps steps
// are summed. A body no contact pushes up (in free fall) gets FOR = 0 throughout.
#pragma once

#include <cstddef>

#include "physics/functional_relation.h"
#include "physics/table_scene.h"

namespace loci {

struct SupportForceParams {
  std::size_t warmupSteps = 24;
  std::size_t averageSteps = 24;
};

class SupportForce {
 public:
  using Params = SupportForceParams;

  explicit SupportForce(Params p = {}) : params_(p) {}

  // FOR(o, o') for every ordered pair of the scene's bodies (the table's row is 0).
  TruthMatrix run(const TableScene& scene, const PhysicsWorldParams& world = {}) const;

 private:
  Params params_;
};

}  // namespace loci
