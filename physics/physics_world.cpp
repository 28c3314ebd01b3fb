#include "physics/physics_world.h"

#include <btBulletDynamicsCommon.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string>

#include "engine/base/error.h"

namespace loci {
namespace {

btVector3 bt(const Eigen::Vector3d& v) { return {btScalar(v.x()), btScalar(v.y()), btScalar(v.z())}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }

btTransform bt(const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return btTransform(btQuaternion(btScalar(q.x()), btScalar(q.y()), btScalar(q.z()), btScalar(q.w())), bt(p.position));
}

Pose toPose(const btTransform& t) {
  Pose p;
  p.position = eig(t.getOrigin());
  const btQuaternion q = t.getRotation();
  p.orientation = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized();
  return p;
}

// Bullet's deactivation time is a global: set once, and every world must agree.
void setDeactivationTime(double seconds) {
  static std::once_flag once;
  static double chosen = 0.0;
  std::call_once(once, [&] {
    chosen = seconds;
    gDeactivationTime = btScalar(seconds);
  });
  LOCI_REQUIRE(chosen == seconds, "PhysicsWorldParams: every world must use the same sleepSeconds");
}

// An axis-aligned box part (8 vertices, each at the low or high end of every axis) is
// simulated as a Bullet box: box-box contacts are cheaper and steadier than hulls'.
bool axisAlignedBox(const std::vector<Eigen::Vector3d>& part, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  if (part.size() != 8) return false;
  lo = hi = part.front();
  for (const auto& v : part) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  for (const auto& v : part)
    for (int k = 0; k < 3; ++k)
      if (std::abs(v(k) - lo(k)) > 1e-12 && std::abs(v(k) - hi(k)) > 1e-12) return false;
  return ((hi - lo).array() > 0).all();
}

// A body's collision shape built once per thread: the shape, the shapes it owns, the
// transform from the body frame to its principal axes and the inertia of unit mass.
struct CachedShape {
  std::vector<std::unique_ptr<btCollisionShape>> owned;
  btCollisionShape* fixed = nullptr;    // static and kinematic use (body frame)
  btCollisionShape* dynamic = nullptr;  // compounds: children in the principal frame
  btTransform com = btTransform::getIdentity();
  btVector3 unitInertia{0, 0, 0};

  btCollisionShape* keep(std::unique_ptr<btCollisionShape> s) {
    owned.push_back(std::move(s));
    return owned.back().get();
  }

  // The convex hull of the points shrunk by the margin (Bullet adds it back).
  btCollisionShape* hull(const std::vector<Eigen::Vector3d>& points, double margin) {
    std::vector<double> coords;
    for (const auto& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
    btConvexHullComputer computer;
    const btScalar shrunk = computer.compute(coords.data(), 3 * sizeof(double), static_cast<int>(points.size()),
                                             btScalar(margin), btScalar(0.3));
    auto shape = std::make_unique<btConvexHullShape>();
    for (int i = 0; i < computer.vertices.size(); ++i) shape->addPoint(computer.vertices[i], false);
    shape->recalcLocalAabb();
    shape->setMargin(shrunk > 0 ? shrunk : btScalar(margin));
    return keep(std::move(shape));
  }

  CachedShape(const BodyShape& s, double margin) {
    const Eigen::Vector3d h = 0.5 * s.extent();
    const btScalar small = btScalar(std::min(margin, 0.25 * h.minCoeff()));
    switch (s.type()) {
      case BodyType::Box:
      case BodyType::Table: fixed = keep(std::make_unique<btBoxShape>(bt(h))), fixed->setMargin(small); break;
      case BodyType::Cylinder: fixed = keep(std::make_unique<btCylinderShapeZ>(bt(h))), fixed->setMargin(small); break;
      case BodyType::Sphere: fixed = keep(std::make_unique<btSphereShape>(btScalar(h.x()))); break;
      case BodyType::Polyhedron: fixed = hull(s.geometry().localParts().front(), margin); break;
      case BodyType::HollowBox:
      case BodyType::HollowPolyhedron: {
        auto compound = std::make_unique<btCompoundShape>();
        for (const auto& part : s.geometry().localParts()) {
          Eigen::Vector3d lo, hi;
          if (!axisAlignedBox(part, lo, hi)) {
            compound->addChildShape(btTransform::getIdentity(), hull(part, margin));
            continue;
          }
          const Eigen::Vector3d half = 0.5 * (hi - lo);
          btCollisionShape* box = keep(std::make_unique<btBoxShape>(bt(half)));
          box->setMargin(btScalar(std::min(margin, 0.25 * half.minCoeff())));
          compound->addChildShape(btTransform(btQuaternion::getIdentity(), bt(0.5 * (lo + hi))), box);
        }
        // Principal axes of the parts (mass by volume), children re-expressed in them.
        std::vector<btScalar> masses;
        for (double v : s.partVolumes()) masses.push_back(btScalar(v / s.volume()));
        compound->calculatePrincipalAxisTransform(masses.data(), com, unitInertia);
        auto shifted = std::make_unique<btCompoundShape>();
        for (int i = 0; i < compound->getNumChildShapes(); ++i)
          shifted->addChildShape(com.inverse() * compound->getChildTransform(i), compound->getChildShape(i));
        fixed = keep(std::move(compound));
        dynamic = keep(std::move(shifted));
        return;
      }
    }
    dynamic = fixed;
    fixed->calculateLocalInertia(1, unitInertia);
  }
};

// The cache key: the shape's whole content (type, extent, vertices) and the margin.
std::string shapeKey(const BodyShape& s, double margin) {
  std::string key;
  const auto put = [&key](const void* p, std::size_t n) { key.append(static_cast<const char*>(p), n); };
  const int type = static_cast<int>(s.type());
  put(&type, sizeof type);
  put(&margin, sizeof margin);
  put(s.extent().data(), 3 * sizeof(double));
  for (const auto& part : s.geometry().localParts()) {
    const std::size_t n = part.size();
    put(&n, sizeof n);
    for (const auto& v : part) put(v.data(), 3 * sizeof(double));
  }
  return key;
}

constexpr std::size_t kMaxCachedShapes = 512;

}  // namespace

struct PhysicsWorld::Impl {
  // Bullet's world machinery, kept per thread between worlds.
  struct Core {
    btDefaultCollisionConfiguration config;
    btCollisionDispatcher dispatcher{&config};
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  };
  struct Pool {
    std::vector<std::unique_ptr<Core>> cores;
    std::map<std::string, std::unique_ptr<CachedShape>> shapes;
    std::size_t liveWorlds = 0;
    std::size_t steps = 0;
  };
  static thread_local Pool pool;

  std::unique_ptr<Core> core;
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  std::vector<btTransform> comFrame;  // body frame -> Bullet's principal-axes frame
  double time = 0.0;

  Impl() {
    // The shapes are dropped only when no world of this thread holds one.
    if (pool.liveWorlds == 0 && pool.shapes.size() > kMaxCachedShapes) pool.shapes.clear();
    ++pool.liveWorlds;
    if (pool.cores.empty()) {
      core = std::make_unique<Core>();
    } else {
      core = std::move(pool.cores.back());
      pool.cores.pop_back();
    }
  }

  ~Impl() {
    for (auto& b : bodies) core->world.removeRigidBody(b.get());
    bodies.clear();
    // Back to the state of a fresh world: empty broadphase sets and counters, solver seed.
    core->broadphase.resetPool(&core->dispatcher);
    core->solver.reset();
    pool.cores.push_back(std::move(core));
    --pool.liveWorlds;
  }

  static const CachedShape& shape(const BodyShape& s, double margin) {
    std::string key = shapeKey(s, margin);
    auto it = pool.shapes.find(key);
    if (it != pool.shapes.end()) return *it->second;
    return *pool.shapes.emplace(std::move(key), std::make_unique<CachedShape>(s, margin)).first->second;
  }
};

thread_local PhysicsWorld::Impl::Pool PhysicsWorld::Impl::pool;

PhysicsWorld::PhysicsWorld(Params p) : params_(p) {
  LOCI_REQUIRE(params_.timeStep > 0 && params_.solverIterations > 0 && params_.margin > 0 && params_.sleepSeconds >= 0,
               "PhysicsWorldParams: time step, solver iterations and margin must be positive");
  if (params_.sleepSeconds > 0) setDeactivationTime(params_.sleepSeconds);
  impl_ = std::make_unique<Impl>();
  impl_->core->world.setGravity(btVector3(0, 0, btScalar(-params_.gravity)));
  impl_->core->world.getSolverInfo().m_numIterations = params_.solverIterations;
}

PhysicsWorld::~PhysicsWorld() = default;
PhysicsWorld::PhysicsWorld(PhysicsWorld&&) noexcept = default;
PhysicsWorld& PhysicsWorld::operator=(PhysicsWorld&&) noexcept = default;

std::size_t PhysicsWorld::size() const { return impl_->bodies.size(); }
double PhysicsWorld::time() const { return impl_->time; }

std::size_t PhysicsWorld::add(const BodyShape& shape, const Pose& at, double mass, double friction, BodyMotion motion) {
  LOCI_REQUIRE(friction >= 0 && std::isfinite(friction), "PhysicsWorld::add: friction must be >= 0");
  LOCI_REQUIRE(motion != BodyMotion::Dynamic || (mass > 0 && std::isfinite(mass)),
               "PhysicsWorld::add: a dynamic body needs a positive mass");
  Impl& w = *impl_;
  const CachedShape& cached = Impl::shape(shape, params_.margin);
  const bool dynamic = motion == BodyMotion::Dynamic;
  const btScalar m = dynamic ? btScalar(mass) : btScalar(0);
  const btTransform com = dynamic ? cached.com : btTransform::getIdentity();
  btRigidBody::btRigidBodyConstructionInfo info(m, nullptr, dynamic ? cached.dynamic : cached.fixed,
                                                dynamic ? cached.unitInertia * m : btVector3(0, 0, 0));
  info.m_startWorldTransform = bt(at) * com;
  info.m_friction = btScalar(friction);
  info.m_restitution = 0;
  info.m_linearDamping = btScalar(params_.linearDamping);
  info.m_angularDamping = btScalar(params_.angularDamping);
  info.m_linearSleepingThreshold = btScalar(params_.sleepLinearSpeed);
  info.m_angularSleepingThreshold = btScalar(params_.sleepAngularSpeed);
  if (shape.type() == BodyType::Sphere || shape.type() == BodyType::Cylinder) {
    info.m_rollingFriction = btScalar(params_.rollingFriction);
    info.m_spinningFriction = btScalar(params_.rollingFriction);
  }
  auto body = std::make_unique<btRigidBody>(info);
  if (motion == BodyMotion::Kinematic) body->setCollisionFlags(body->getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
  if (params_.sleepSeconds <= 0 || motion == BodyMotion::Kinematic) body->setActivationState(DISABLE_DEACTIVATION);
  body->setUserIndex(static_cast<int>(w.bodies.size()));
  w.core->world.addRigidBody(body.get());
  w.bodies.push_back(std::move(body));
  w.comFrame.push_back(com);
  return w.bodies.size() - 1;
}

void PhysicsWorld::step() {
  impl_->core->world.stepSimulation(btScalar(params_.timeStep), 0);
  impl_->time += params_.timeStep;
  ++Impl::pool.steps;
}

std::size_t PhysicsWorld::threadSteps() { return Impl::pool.steps; }

Pose PhysicsWorld::pose(std::size_t i) const {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  return toPose(impl_->bodies[i]->getWorldTransform() * impl_->comFrame[i].inverse());
}

Eigen::Vector3d PhysicsWorld::velocity(std::size_t i) const {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  return eig(impl_->bodies[i]->getLinearVelocity());
}

Eigen::Vector3d PhysicsWorld::angularVelocity(std::size_t i) const {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  return eig(impl_->bodies[i]->getAngularVelocity());
}

void PhysicsWorld::setPose(std::size_t i, const Pose& p) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  btRigidBody& b = *impl_->bodies[i];
  const btTransform t = bt(p) * impl_->comFrame[i];
  b.setWorldTransform(t);
  if (b.isKinematicObject()) return;  // Bullet derives the velocity from the last pose
  b.setInterpolationWorldTransform(t);
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.clearForces();
  b.activate(true);
}

void PhysicsWorld::setVelocity(std::size_t i, const Eigen::Vector3d& v) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  impl_->bodies[i]->setLinearVelocity(bt(v));
  impl_->bodies[i]->activate(true);
}

void PhysicsWorld::applyForce(std::size_t i, const Eigen::Vector3d& f) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  impl_->bodies[i]->applyCentralForce(bt(f));
}

void PhysicsWorld::setGravity(std::size_t i, const Eigen::Vector3d& g) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  btRigidBody& b = *impl_->bodies[i];
  b.setFlags(b.getFlags() | BT_DISABLE_WORLD_GRAVITY);
  b.setGravity(bt(g));
}

void PhysicsWorld::keepAwake(std::size_t i) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  impl_->bodies[i]->setActivationState(DISABLE_DEACTIVATION);
}

void PhysicsWorld::sleep(std::size_t i) {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  LOCI_REQUIRE(params_.sleepSeconds > 0, "PhysicsWorld::sleep: bodies of this world never sleep (sleepSeconds 0)");
  btRigidBody& b = *impl_->bodies[i];
  LOCI_REQUIRE(!b.isStaticOrKinematicObject(), "PhysicsWorld::sleep: only a dynamic body sleeps");
  b.setLinearVelocity(btVector3(0, 0, 0));
  b.setAngularVelocity(btVector3(0, 0, 0));
  b.forceActivationState(ISLAND_SLEEPING);
}

bool PhysicsWorld::asleep(std::size_t i) const {
  LOCI_REQUIRE(i < size(), "PhysicsWorld: no such body");
  return impl_->bodies[i]->getActivationState() == ISLAND_SLEEPING;
}

std::vector<ContactForce> PhysicsWorld::contacts() const {
  std::vector<ContactForce> out;
  btCollisionDispatcher& d = impl_->core->dispatcher;
  const double dt = params_.timeStep;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    const auto a = static_cast<std::size_t>(pm->getBody0()->getUserIndex());
    const auto b = static_cast<std::size_t>(pm->getBody1()->getUserIndex());
    for (int k = 0; k < pm->getNumContacts(); ++k) {
      const btManifoldPoint& pt = pm->getContactPoint(k);
      if (pt.getDistance() > btScalar(params_.margin)) continue;
      ContactForce c;
      c.a = a;
      c.b = b;
      c.point = 0.5 * (eig(pt.getPositionWorldOnA()) + eig(pt.getPositionWorldOnB()));
      c.normal = eig(pt.m_normalWorldOnB);
      c.forceOnA = (pt.m_appliedImpulse * eig(pt.m_normalWorldOnB) +
                    pt.m_appliedImpulseLateral1 * eig(pt.m_lateralFrictionDir1) +
                    pt.m_appliedImpulseLateral2 * eig(pt.m_lateralFrictionDir2)) / dt;
      out.push_back(c);
    }
  }
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> PhysicsWorld::touching() const {
  std::set<std::pair<std::size_t, std::size_t>> pairs;
  btCollisionDispatcher& d = impl_->core->dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    bool touch = false;
    for (int k = 0; k < pm->getNumContacts() && !touch; ++k)
      touch = pm->getContactPoint(k).getDistance() <= btScalar(params_.margin);
    if (!touch) continue;
    const auto a = static_cast<std::size_t>(pm->getBody0()->getUserIndex());
    const auto b = static_cast<std::size_t>(pm->getBody1()->getUserIndex());
    pairs.insert(std::minmax(a, b));
  }
  return {pairs.begin(), pairs.end()};
}

}  // namespace loci
