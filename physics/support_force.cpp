#include "physics/support_force.h"

#include <algorithm>

namespace loci {

TruthMatrix SupportForce::run(const TableScene& scene, const PhysicsWorldParams& worldParams) const {
  // Sleeping bodies keep the impulses of their last solved step: keep all awake.
  PhysicsWorldParams awake = worldParams;
  awake.sleepSeconds = 0.0;
  PhysicsWorld world(awake);
  scene.addTo(world);  // all present: world indices are scene indices
  world.step(params_.warmupSteps);
  const std::size_t n = scene.size();
  TruthMatrix up = zeroTruths(n);
  for (std::size_t s = 0; s < params_.averageSteps; ++s) {
    world.step();
    for (const ContactForce& c : world.contacts()) {
      // The force on a is forceOnA, on b its opposite; gravity is along -z.
      up(static_cast<Eigen::Index>(c.a), static_cast<Eigen::Index>(c.b)) += std::max(0.0, c.forceOnA.z());
      up(static_cast<Eigen::Index>(c.b), static_cast<Eigen::Index>(c.a)) += std::max(0.0, -c.forceOnA.z());
    }
  }
  for (Eigen::Index o = 0; o < up.rows(); ++o) {
    const double total = up.row(o).sum();
    if (total > 0) up.row(o) /= total;
  }
  up.row(0).setZero();  // the table is fixed: nothing supports it
  return up;
}

}  // namespace loci
