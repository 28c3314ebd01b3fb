#include "physics/location_control.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace loci {

double LocationControl::minimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
}

double LocationControl::minimumJerkRate(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return 30.0 * t * t * (1.0 - t) * (1.0 - t);
}

Eigen::Vector3d upperHemisphereDirection(SeededRandom& rng) {
  for (;;) {
    Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    if (d.norm() < 1e-9) continue;
    d.normalize();
    d.z() = std::abs(d.z());
    return d;
  }
}

std::vector<bool> LocationControl::trial(const TableScene& scene, std::size_t mover, const Eigen::Vector3d& d,
                                         const PhysicsWorldParams& worldParams) const {
  PhysicsWorld world(worldParams);
  scene.addTo(world, WorldSetup{{}, mover, false, params_.startAsleep});
  const double dt = worldParams.timeStep;
  const auto steps = static_cast<std::size_t>(std::max(1.0, std::round(params_.seconds / dt)));
  std::vector<std::size_t> following(scene.size(), 0);
  // A body follows when it keeps up for `need` steps; one that has missed more than
  // steps - need cannot, and once that holds for every body but those already
  // following enough, the rest of the trial changes nothing.
  const double need = params_.share * static_cast<double>(steps);
  const auto decided = [&](std::size_t k) {
    for (std::size_t o = 1; o < scene.size(); ++o) {
      if (o == mover) continue;
      const double f = static_cast<double>(following[o]), missed = static_cast<double>(k - following[o]);
      if (f < need && missed <= static_cast<double>(steps) - need) return false;
    }
    return true;
  };
  const Pose start = scene.bodies[mover].pose;
  for (std::size_t k = 1; k <= steps; ++k) {
    const double tau = static_cast<double>(k) / static_cast<double>(steps);
    Pose at = start;
    at.position += params_.distance * minimumJerk(tau) * d;
    world.setPose(mover, at);
    world.step();
    // The mover's velocity over this step (what Bullet gives the kinematic body).
    const double sPrev = minimumJerk(static_cast<double>(k - 1) / static_cast<double>(steps));
    const Eigen::Vector3d vMover = params_.distance * (minimumJerk(tau) - sPrev) / dt * d;
    for (std::size_t o = 1; o < scene.size(); ++o)
      if (o != mover && (world.velocity(o) - vMover).norm() < params_.velocityThreshold) ++following[o];
    if (params_.stopWhenDecided && decided(k)) break;
  }
  std::vector<bool> out(scene.size(), false);
  for (std::size_t o = 1; o < scene.size(); ++o)
    out[o] = o != mover && static_cast<double>(following[o]) >= need;
  return out;
}

TruthMatrix LocationControl::run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world) const {
  LOCI_REQUIRE(params_.trials > 0 && params_.distance > 0 && params_.seconds > 0, "LocationControlParams: must be positive");
  const std::size_t n = scene.size();
  TruthMatrix loc = zeroTruths(n);
  for (std::size_t mover = 0; mover < n; ++mover)
    for (std::size_t i = 0; i < params_.trials; ++i) {
      const std::vector<bool> f = trial(scene, mover, upperHemisphereDirection(rng), world);
      for (std::size_t o = 1; o < n; ++o)
        if (f[o]) loc(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(mover)) += 1.0 / static_cast<double>(params_.trials);
    }
  return loc;
}

}  // namespace loci
