#include "physics/table_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/base/error.h"
#include "geometry/convex_polytope.h"

namespace loci {
namespace {

// Distance from the body frame origin (the centre of mass) to its farthest vertex.
double boundingRadius(const BodyShape& s) {
  double r = 0.0;
  for (const auto& part : s.geometry().localParts())
    for (const auto& v : part) r = std::max(r, v.norm());
  return r;
}

// k points on the ellipsoid with semi-axes `axes`, directions uniform.
std::vector<Eigen::Vector3d> ellipsoidPoints(std::size_t k, const Eigen::Vector3d& axes, SeededRandom& rng) {
  std::vector<Eigen::Vector3d> pts;
  while (pts.size() < k) {
    const Eigen::Vector3d d(rng.normal(), rng.normal(), rng.normal());
    if (d.norm() < 1e-9) continue;
    pts.push_back(d.normalized().cwiseProduct(axes));
  }
  return pts;
}

}  // namespace

Eigen::Quaterniond randomRotation(SeededRandom& rng) {
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  if (q.norm() < 1e-12) return Eigen::Quaterniond::Identity();
  return q.normalized();
}

BodyShape randomBodyShape(BodyType type, SeededRandom& rng, const TableSceneParams& p) {
  const auto u = [&](double lo, double hi) { return rng.uniform(lo, hi); };
  switch (type) {
    case BodyType::Box: return BodyShape::box({u(p.boxMin, p.boxMax), u(p.boxMin, p.boxMax), u(p.boxMin, p.boxMax)});
    case BodyType::Cylinder: return BodyShape::cylinder(u(p.radiusMin, p.radiusMax), u(p.heightMin, p.heightMax));
    case BodyType::Sphere: return BodyShape::sphere(u(p.sphereMin, p.sphereMax));
    case BodyType::HollowBox:
      return BodyShape::hollowBox({u(p.hollowMin, p.hollowMax), u(p.hollowMin, p.hollowMax),
                                   u(p.hollowHeightMin, p.hollowHeightMax)},
                                  p.wall);
    case BodyType::Polyhedron:
    case BodyType::HollowPolyhedron: {
      const bool hollow = type == BodyType::HollowPolyhedron;
      const double lo = hollow ? p.hollowPolyMin : p.polyMin, hi = hollow ? p.hollowPolyMax : p.polyMax;
      // Random points can (rarely) be nearly flat or leave no wall: draw again.
      for (int attempt = 0; attempt < 100; ++attempt) {
        const std::size_t k = 6 + rng.index(hollow ? 4 : 7);  // a hollow one has a slab per facet
        const auto pts = ellipsoidPoints(k, Eigen::Vector3d(u(lo, hi), u(lo, hi), u(lo, hi)), rng);
        if (!ConvexPolytope::spansVolume(pts, 0.05)) continue;
        try {
          return hollow ? BodyShape::hollowPolyhedron(pts, p.wall) : BodyShape::polyhedron(pts);
        } catch (const InvalidArgument&) {
          continue;
        }
      }
      throw InvalidArgument("randomBodyShape: no valid polyhedron in 100 draws");
    }
    case BodyType::Table: return BodyShape::table(p.tableSize);
  }
  throw InvalidArgument("randomBodyShape: unknown type");
}

TableScene TableScene::randomBodies(SeededRandom& rng, const Params& p) {
  LOCI_REQUIRE(p.minObjects >= 1 && p.minObjects <= p.maxObjects, "TableSceneParams: need 1 <= minObjects <= maxObjects");
  LOCI_REQUIRE(!p.types.empty(), "TableSceneParams: no object types");
  LOCI_REQUIRE(p.minFriction >= 0 && p.minFriction <= p.maxFriction && p.density > 0,
               "TableSceneParams: bad friction range or density");
  TableScene s;
  SimBody table{BodyShape::table(p.tableSize), Pose{}, p.tableFriction, 0.0};
  table.pose.position = Eigen::Vector3d(0, 0, p.tableTop - 0.5 * p.tableSize.z());
  s.bodies.push_back(std::move(table));
  const std::size_t n = p.minObjects + rng.index(p.maxObjects - p.minObjects + 1);
  for (std::size_t i = 0; i < n; ++i) {
    const BodyType t = p.types[rng.index(p.types.size())];
    BodyShape shape = randomBodyShape(t, rng, p);
    const double mass = p.density * shape.volume();
    s.bodies.push_back(SimBody{std::move(shape), Pose{}, rng.uniform(p.minFriction, p.maxFriction), mass});
  }
  s.redraw(rng, p);
  return s;
}

Pose TableScene::dropPose(std::size_t i, double bottom, SeededRandom& rng, const Params& p) const {
  Pose pose;
  const BodyShape& shape = bodies[i].shape;
  if (shape.hollow()) {
    const double yaw = rng.uniform(0.0, 2.0 * std::numbers::pi), tilt = rng.uniform(0.0, p.hollowTilt),
                 axis = rng.uniform(0.0, 2.0 * std::numbers::pi);
    pose.orientation = Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(axis), std::sin(axis), 0)) *
                       Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  } else {
    pose.orientation = randomRotation(rng);
  }
  const double x = rng.uniform(-p.dropHalfWidth, p.dropHalfWidth), y = rng.uniform(-p.dropHalfWidth, p.dropHalfWidth);
  pose.position = Eigen::Vector3d(x, y, p.tableTop + bottom + boundingRadius(shape));
  return pose;
}

void TableScene::redraw(SeededRandom& rng, const Params& p) {
  std::vector<std::size_t> order;
  for (std::size_t i = 1; i < bodies.size(); ++i) order.push_back(i);
  std::stable_partition(order.begin(), order.end(), [&](std::size_t i) { return bodies[i].shape.hollow(); });
  double bottom = 0.02;
  for (std::size_t i : order) {
    bodies[i].pose = dropPose(i, bottom, rng, p);
    bottom += 2.0 * boundingRadius(bodies[i].shape) + 0.02;
  }
  settled = false;
  settleSeconds = 0.0;
  redrops = 0;
}

void TableScene::settle(SeededRandom& rng, const Params& p) {
  PhysicsWorld world(p.world);
  addTo(world);
  const double dt = p.world.timeStep;
  const auto per = static_cast<std::size_t>(std::max(1.0, std::round(p.checkSeconds / dt)));
  const double half = 0.5 * p.tableSize.x(), halfY = 0.5 * p.tableSize.y();
  double calm = 0.0;
  settled = false;
  redrops = 0;
  while (world.time() < p.maxSettleSeconds && !settled) {
    world.step(per);
    double top = p.tableTop;
    for (std::size_t i = 1; i < bodies.size(); ++i)
      top = std::max(top, world.pose(i).position.z() + boundingRadius(bodies[i].shape));
    bool fell = false;
    for (std::size_t i = 1; i < bodies.size(); ++i) {
      const Eigen::Vector3d at = world.pose(i).position;
      if (at.z() > p.tableTop - 0.05 && std::abs(at.x()) < half + 0.05 && std::abs(at.y()) < halfY + 0.05) continue;
      if (++redrops > p.maxRedrops) break;
      const Pose again = dropPose(i, top - p.tableTop + 0.05, rng, p);
      world.setPose(i, again);
      top = again.position.z() + boundingRadius(bodies[i].shape);
      fell = true;
    }
    if (redrops > p.maxRedrops) break;
    bool still = !fell;
    for (std::size_t i = 1; i < bodies.size() && still; ++i)
      still = world.velocity(i).norm() < p.linearTolerance && world.angularVelocity(i).norm() < p.angularTolerance;
    calm = still ? calm + static_cast<double>(per) * dt : 0.0;
    settled = calm >= p.calmSeconds - 1e-9;
  }
  for (std::size_t i = 1; i < bodies.size(); ++i) bodies[i].pose = world.pose(i);
  settleSeconds = world.time();
}

std::vector<std::optional<std::size_t>> TableScene::addTo(PhysicsWorld& world, const WorldSetup& setup) const {
  LOCI_REQUIRE(setup.present.empty() || setup.present.size() == bodies.size(), "WorldSetup: present has the wrong size");
  LOCI_REQUIRE(!setup.kinematic || *setup.kinematic < bodies.size(), "WorldSetup: no such kinematic body");
  std::vector<std::optional<std::size_t>> index(bodies.size());
  // Near an absent body: its bounding sphere within the slack of the absent one's.
  const auto nearAbsent = [&](std::size_t i) {
    constexpr double slack = 0.01;
    for (std::size_t j = 0; j < bodies.size(); ++j)
      if (!setup.present.empty() && !setup.present[j] &&
          (bodies[i].pose.position - bodies[j].pose.position).norm() <
              boundingRadius(bodies[i].shape) + boundingRadius(bodies[j].shape) + slack)
        return true;
    return false;
  };
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    if (!setup.present.empty() && !setup.present[i]) continue;
    const SimBody& b = bodies[i];
    BodyMotion m = (b.mass > 0 && !setup.fixed) ? BodyMotion::Dynamic : BodyMotion::Static;
    if (setup.kinematic == i) m = BodyMotion::Kinematic;
    index[i] = world.add(b.shape, b.pose, b.mass, b.friction, m);
    if (setup.asleep && m == BodyMotion::Dynamic && !nearAbsent(i)) world.sleep(*index[i]);
  }
  return index;
}

void TableScene::print(std::ostream& os) const {
  os << "TableScene(" << bodies.size() - 1 << " objects, " << (settled ? "settled" : "not settled") << " after "
     << settleSeconds << " s, " << redrops << " redrops)";
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    os << "\n  " << i << ": ";
    bodies[i].shape.print(os);
    os << " at ";
    bodies[i].pose.print(os);
    os << ", friction " << bodies[i].friction << ", mass " << bodies[i].mass;
  }
}

}  // namespace loci
