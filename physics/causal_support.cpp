#include "physics/causal_support.h"

#include <cmath>

namespace loci {

std::vector<bool> CausalSupport::moved(const TableScene& scene, const std::vector<bool>& present,
                                       const PhysicsWorldParams& worldParams) const {
  PhysicsWorld world(worldParams);
  const auto index = scene.addTo(world, WorldSetup{present, std::nullopt, false});
  const auto steps = static_cast<std::size_t>(std::lround(params_.seconds / worldParams.timeStep));
  // Once every body sleeps nothing moves again (no body is driven), so the poses are final.
  const auto allAsleep = [&] {
    for (std::size_t i = 1; i < scene.size(); ++i)
      if (index[i] && !world.asleep(*index[i])) return false;
    return true;
  };
  for (std::size_t k = 0; k < steps; ++k) {
    world.step();
    if (params_.stopWhenAsleep && allAsleep()) break;
  }
  std::vector<bool> out(scene.size(), false);
  for (std::size_t i = 1; i < scene.size(); ++i)
    if (index[i])
      out[i] = (world.pose(*index[i]).position - scene.bodies[i].pose.position).norm() > params_.moveThreshold;
  return out;
}

TruthMatrix CausalSupport::run(const TableScene& scene, const PhysicsWorldParams& world) const {
  const std::size_t n = scene.size();
  TruthMatrix sup = zeroTruths(n);
  const std::vector<bool> baseline = moved(scene, std::vector<bool>(n, true), world);
  for (std::size_t removed = 0; removed < n; ++removed) {
    std::vector<bool> present(n, true);
    present[removed] = false;
    const std::vector<bool> m = moved(scene, present, world);
    for (std::size_t o = 1; o < n; ++o)
      if (o != removed && m[o] && !baseline[o]) sup(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(removed)) = 1.0;
  }
  return sup;
}

}  // namespace loci
