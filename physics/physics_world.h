// A Bullet rigid-body world behind a small interface, so no loci header includes
// Bullet: bodies from BodyShape (boxes, cylinders and spheres as Bullet's primitives,
// the rest as convex hulls, compounds with their principal inertia), fixed time steps,
// poses and velocities, kinematic motion, external forces and the contact forces of
// the last step.
//
// Convex hulls are shrunk by the collision margin before Bullet adds it back, so the
// simulated surface is the loci geometry's (with edges rounded by the margin). Single
// precision (Debian's bullet.pc); one world is used by one thread.
//
// Reproducibility: a world built and stepped the same way gives the same result. The
// micro-experiments build thousands of short-lived worlds, so each thread keeps the
// Bullet machinery of finished worlds (collision configuration, dispatcher, broadphase,
// solver) and their collision shapes (keyed by the shape's full content) for the next
// one, reset to the state of a fresh world (Bullet's resetPool and solver reset); the
// tests check that a reused world repeats a fresh one exactly.
//
// Sleeping: with sleepSeconds > 0 a body slower than the sleep speeds for that long is
// put to sleep (Bullet islands; a body touched by a moving one wakes up), which makes
// the mostly resting scenes cheap to step. Bullet's deactivation time is one global;
// the first world that sleeps sets it, and all must use the same value.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "geometry/pose.h"
#include "physics/body_shape.h"

namespace loci {

struct PhysicsWorldParams {
  double timeStep = 1.0 / 120.0;  // seconds per step
  double gravity = 9.81;          // along -z
  int solverIterations = 10;
  double margin = 0.002;          // collision margin (metres)
  double rollingFriction = 0.002; // spheres and cylinders, so they come to rest
  double linearDamping = 0.0;
  double angularDamping = 0.05;
  double sleepSeconds = 0.1;       // 0: bodies never sleep
  double sleepLinearSpeed = 0.01;  // m/s
  double sleepAngularSpeed = 0.05; // rad/s
};

enum class BodyMotion { Dynamic, Static, Kinematic };

// A contact point of the last step, between bodies a and b.
struct ContactForce {
  std::size_t a = 0, b = 0;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   // unit, from b towards a
  Eigen::Vector3d forceOnA = Eigen::Vector3d::Zero();  // normal and friction (N); b gets minus this
};

class PhysicsWorld {
 public:
  using Params = PhysicsWorldParams;

  explicit PhysicsWorld(Params p = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;
  PhysicsWorld(PhysicsWorld&&) noexcept;
  PhysicsWorld& operator=(PhysicsWorld&&) noexcept;

  // Adds a body with its body frame at `pose`; returns its index (0, 1, ...). Static and
  // kinematic bodies ignore the mass. Throws InvalidArgument for a mass <= 0 of a
  // dynamic body or a friction < 0.
  std::size_t add(const BodyShape& shape, const Pose& pose, double mass, double friction, BodyMotion motion);
  std::size_t size() const;

  // One time step (external forces set since the last step act during it, then clear).
  void step();
  void step(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) step();
  }
  double time() const;

  Pose pose(std::size_t body) const;  // of the body frame (centre of mass at its origin)
  Eigen::Vector3d velocity(std::size_t body) const;
  Eigen::Vector3d angularVelocity(std::size_t body) const;
  // Moves a body: kinematic bodies get the velocity that reaches the pose in one step;
  // dynamic ones are placed there at rest.
  void setPose(std::size_t body, const Pose& pose);
  void setVelocity(std::size_t body, const Eigen::Vector3d& v);
  // A force through the centre of mass during the next step.
  void applyForce(std::size_t body, const Eigen::Vector3d& force);
  // The body's own gravity instead of the world's (zero: a body that flies straight).
  void setGravity(std::size_t body, const Eigen::Vector3d& g);
  // Keeps a body awake (one that is pushed must not fall asleep).
  void keepAwake(std::size_t body);
  // Puts a dynamic body to sleep at rest: it is not simulated until a moving body
  // touches it (Bullet islands, or a kinematic body's contact), which then wakes it.
  // A settled scene rebuilt asleep costs nothing where nothing disturbs it. Throws
  // InvalidArgument for a static or kinematic body or when sleepSeconds is 0.
  void sleep(std::size_t body);
  bool asleep(std::size_t body) const;

  // Contact points of the last step with their forces (impulse / time step).
  std::vector<ContactForce> contacts() const;
  // Index pairs (a < b) of bodies in contact after the last step.
  std::vector<std::pair<std::size_t, std::size_t>> touching() const;

  const Params& params() const { return params_; }

  // Steps taken by all worlds of the calling thread so far (for benchmarks).
  static std::size_t threadSteps();

 private:
  struct Impl;
  Params params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loci
