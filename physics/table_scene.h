// Random table scenes (reference Sec. III-A and IV): a fixed square table and 2 to 10
// random rigid bodies of the six object types, dropped from above it and left to
// settle; bodies that fall off are dropped again. Friction is drawn per body, density
// is uniform, restitution 0 (physics_world.h).
//
// Bodies are dropped in a column over the middle of the table, hollow ones first and
// open side up (tilted at most hollowTilt), so that things land in containers about as
// often as on them; solid bodies get a uniformly random orientation. A scene has
// settled when every body has stayed slower than the tolerances for calmSeconds; one
// that does not within maxSettleSeconds, or needs more than maxRedrops drops again, is
// reported unsettled (the caller draws another).
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>

#include <Eigen/Core>

#include "engine/base/seeded_random.h"
#include "geometry/pose.h"
#include "physics/body_shape.h"
#include "physics/physics_world.h"

namespace loci {

struct TableSceneParams {
  std::size_t minObjects = 2;
  std::size_t maxObjects = 10;
  std::vector<BodyType> types = objectTypes();  // drawn uniformly
  Eigen::Vector3d tableSize{1.0, 1.0, 0.05};
  double tableTop = 0.725;  // height of the table's top face (metres)
  double tableFriction = 0.6;
  double minFriction = 0.2, maxFriction = 1.0;  // per body, uniform
  double density = 500.0;                       // kg / m^3
  double dropHalfWidth = 0.2;                   // drop positions uniform over this square
  double hollowTilt = 0.15;                     // radians
  double wall = 0.008;                          // hollow bodies' wall thickness
  // Sizes (metres): box edges; cylinder radius and height; sphere radius; polyhedron
  // semi-axes (points on a random ellipsoid); hollow box edges (x, y) and height.
  double boxMin = 0.03, boxMax = 0.2;
  double radiusMin = 0.02, radiusMax = 0.08;
  double heightMin = 0.03, heightMax = 0.2;
  double sphereMin = 0.02, sphereMax = 0.07;
  double polyMin = 0.03, polyMax = 0.12;
  double hollowMin = 0.1, hollowMax = 0.3, hollowHeightMin = 0.06, hollowHeightMax = 0.2;
  double hollowPolyMin = 0.06, hollowPolyMax = 0.15;
  // Settling.
  double maxSettleSeconds = 10.0;
  double checkSeconds = 0.25;
  double calmSeconds = 0.5;
  double linearTolerance = 0.01;   // m/s
  double angularTolerance = 0.1;   // rad/s
  std::size_t maxRedrops = 20;
  PhysicsWorldParams world;
};

struct SimBody {
  BodyShape shape;
  Pose pose;             // of the body frame
  double friction = 0.5;
  double mass = 0.0;     // 0: the fixed table
};

// Which bodies a world built from a scene holds, and how they move.
struct WorldSetup {
  std::vector<bool> present;             // per body; empty: all
  std::optional<std::size_t> kinematic;  // this body is moved by the caller
  bool fixed = false;                    // every body static (a thrown ball meets a frozen scene)
  // Dynamic bodies start asleep (PhysicsWorld::sleep): a settled scene is at rest, so
  // only what the experiment disturbs is simulated. A body whose bounding sphere comes
  // within 1 cm of an absent body's stays awake, since the absent one may have held it
  // (what rests on it in turn is woken by Bullet's islands once it moves).
  bool asleep = false;
};

class TableScene {
 public:
  using Params = TableSceneParams;

  // bodies[0] is the table; the others are the objects.
  std::vector<SimBody> bodies;
  bool settled = false;
  double settleSeconds = 0.0;
  std::size_t redrops = 0;

  std::size_t size() const { return bodies.size(); }
  static constexpr std::size_t table() { return 0; }

  // Random bodies (the table and 2..10 objects) at their drop poses.
  static TableScene randomBodies(SeededRandom& rng, const Params& p = {});
  // The same bodies at new drop poses (the reference keeps a body set for 5 scenes).
  void redraw(SeededRandom& rng, const Params& p = {});
  // Runs the drop until the scene settles (or gives up: settled stays false).
  void settle(SeededRandom& rng, const Params& p = {});

  // Adds the bodies to `world` in order; result[i] is body i's index there (nullopt
  // when not present).
  std::vector<std::optional<std::size_t>> addTo(PhysicsWorld& world, const WorldSetup& setup = {}) const;

  void print(std::ostream& os) const;

 private:
  // A drop pose for body i, its lowest point `bottom` above the table top.
  Pose dropPose(std::size_t i, double bottom, SeededRandom& rng, const Params& p) const;
};

// A random body of the given type (sizes from the parameters).
BodyShape randomBodyShape(BodyType type, SeededRandom& rng, const TableSceneParams& p = {});
// A rotation uniform over SO(3).
Eigen::Quaterniond randomRotation(SeededRandom& rng);

}  // namespace loci
