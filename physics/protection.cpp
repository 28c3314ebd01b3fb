#include "physics/protection.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"
#include "geometry/world_shape.h"
#include "physics/location_control.h"

namespace loci {
namespace {

// A point uniform on the surface of the shape's parts (area-weighted triangles).
Eigen::Vector3d surfacePoint(const WorldShape& shape, SeededRandom& rng) {
  std::vector<double> areas;
  std::vector<const std::array<Eigen::Vector3d, 3>*> tris;
  for (const auto& part : shape.parts())
    for (const auto& t : part.triangles()) {
      areas.push_back(0.5 * (t[1] - t[0]).cross(t[2] - t[0]).norm());
      tris.push_back(&t);
    }
  const auto& t = *tris[rng.categorical(areas)];
  double a = rng.uniform(), b = rng.uniform();
  if (a + b > 1.0) a = 1.0 - a, b = 1.0 - b;
  return t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]);
}

double farthestVertex(const WorldShape& shape, const Eigen::Vector3d& from) {
  double r = 0.0;
  for (const auto& part : shape.parts())
    for (const auto& v : part.vertices()) r = std::max(r, (v - from).norm());
  return r;
}

}  // namespace

Protection::Protection(Params p) : params_(p), ball_(BodyShape::sphere(p.sphereRadius)) {
  LOCI_REQUIRE(params_.trials > 0 && params_.sphereRadius > 0 && params_.speed > 0, "ProtectionParams: must be positive");
}

bool Protection::trial(const TableScene& scene, std::size_t o, std::size_t other, const Eigen::Vector3d& aim,
                       const Eigen::Vector3d& from, double reach, const PhysicsWorldParams& worldParams) const {
  std::vector<bool> present(scene.size(), false);
  present[o] = present[other] = true;
  PhysicsWorld world(worldParams);
  const auto index = scene.addTo(world, WorldSetup{present, std::nullopt, true});
  const double start = reach + 2.0 * params_.sphereRadius;
  Pose p;
  p.position = aim + start * from;
  const std::size_t ball = world.add(ball_, p, 0.01, 0.0, BodyMotion::Dynamic);
  world.setGravity(ball, Eigen::Vector3d::Zero());
  world.setVelocity(ball, -params_.speed * from);
  const auto steps = static_cast<std::size_t>(std::ceil((start + reach) / params_.speed / worldParams.timeStep));
  bool touchedOther = false;
  for (std::size_t k = 0; k < steps; ++k) {
    world.step();
    for (const auto& [a, b] : world.touching()) {
      if (b != ball) continue;
      if (a == *index[o]) return false;  // o was hit
      if (a == *index[other]) touchedOther = true;
    }
  }
  return touchedOther;
}

TruthMatrix Protection::run(const TableScene& scene, SeededRandom& rng, const PhysicsWorldParams& world) const {
  const std::size_t n = scene.size();
  TruthMatrix pro = zeroTruths(n);
  std::vector<WorldShape> shapes;
  for (const auto& b : scene.bodies) shapes.push_back(WorldShape::place(b.shape.geometry(), b.pose));
  for (std::size_t o = 1; o < n; ++o) {
    for (std::size_t other = 0; other < n; ++other) {
      if (other == o) continue;
      double hits = 0;
      for (std::size_t i = 0; i < params_.trials; ++i) {
        const Eigen::Vector3d aim = surfacePoint(shapes[o], rng);
        const double reach = std::max(farthestVertex(shapes[o], aim), farthestVertex(shapes[other], aim));
        if (trial(scene, o, other, aim, upperHemisphereDirection(rng), reach, world)) hits += 1;
      }
      pro(static_cast<Eigen::Index>(o), static_cast<Eigen::Index>(other)) = hits / static_cast<double>(params_.trials);
    }
  }
  return pro;
}

}  // namespace loci
