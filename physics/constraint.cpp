#include "physics/constraint.h"

#include <cmath>
#include <numbers>

#include "engine/base/error.h"

namespace loci {

bool Constraint::offTable(const TableScene& scene, const Eigen::Vector3d& p) {
  const SimBody& table = scene.bodies[TableScene::table()];
  const Eigen::Vector3d half = 0.5 * table.shape.extent();
  const Eigen::Vector3d c = table.pose.position;
  return std::abs(p.x() - c.x()) > half.x() || std::abs(p.y() - c.y()) > half.y() || p.z() < c.z() + half.z();
}

PushOutcome Constraint::push(const TableScene& scene, std::size_t o, const Eigen::Vector3d& d,
                             std::optional<std::size_t> removed, const PhysicsWorldParams& worldParams) const {
  std::vector<bool> present(scene.size(), true);
  if (removed) present[*removed] = false;
  PhysicsWorld world(worldParams);
  const auto index = scene.addTo(world, WorldSetup{present, std::nullopt, false, params_.startAsleep});
  std::vector<std::size_t> sceneOf(world.size());
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i]) sceneOf[*index[i]] = i;
  const std::size_t body = *index[o];
  world.keepAwake(body);  // pushed against a wall it is slow, but must go on pushing
  const Eigen::Vector3d force = params_.pushFactor * scene.bodies[o].mass * worldParams.gravity * d;
  const double dt = worldParams.timeStep;
  PushOutcome out;
  double slow = 0.0;
  while (world.time() < params_.maxSeconds) {
    world.applyForce(body, force);
    world.step();
    for (const auto& [a, b] : world.touching())
      if (a == body || b == body) out.touched.insert(sceneOf[a == body ? b : a]);
    const Eigen::Vector3d at = world.pose(body).position;
    if (offTable(scene, at) || (at - scene.bodies[o].pose.position).norm() > params_.escapeDistance) {
      out.escaped = true;
      break;
    }
    slow = world.velocity(body).norm() < params_.stuckSpeed ? slow + dt : 0.0;
    if (world.time() > 2.0 * params_.stuckSeconds && slow >= params_.stuckSeconds) break;
  }
  return out;
}

TruthMatrix Constraint::run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world) const {
  LOCI_REQUIRE(params_.trials > 0 && params_.pushFactor > 0 && params_.maxSeconds > 0, "ConstraintParams: must be positive");
  const std::size_t n = scene.size();
  TruthMatrix con = zeroTruths(n);
  for (std::size_t o = 1; o < n; ++o)
    for (std::size_t i = 0; i < params_.trials; ++i) {
      const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
      const Eigen::Vector3d d(std::cos(a), std::sin(a), 0.0);
      const PushOutcome first = push(scene, o, d, std::nullopt, world);
      if (first.escaped) continue;
      for (std::size_t other : first.touched)
        if (push(scene, o, d, other, world).escaped)
          con(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(other)) += 1.0 / static_cast<double>(params_.trials);
    }
  return con;
}

}  // namespace loci
