// PhysicsWorld::sleep: a body put to sleep stays exactly where it is until a moving
// body reaches it, which wakes it; bad uses are typed errors.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "physics/physics_world.h"
#include "tests/physics/physics_fixtures.h"

namespace loci {
namespace {

using testing::bookOnTable;
using testing::kTableTop;

TEST(PhysicsWorld, ASleepingBodyStaysPutUntilSomethingHitsIt) {
  const TableScene s = bookOnTable();
  PhysicsWorld world;
  const auto index = s.addTo(world, WorldSetup{{}, std::nullopt, false, true});
  const std::size_t book = *index[1];
  ASSERT_TRUE(world.asleep(book));
  const Pose before = world.pose(book);
  world.step(60);
  EXPECT_TRUE(world.asleep(book));
  EXPECT_EQ(world.pose(book).position, before.position);

  // A ball dropped onto the book wakes it: the book is simulated again.
  Pose above;
  above.position = before.position + Eigen::Vector3d(0, 0, 0.1);
  world.add(BodyShape::sphere(0.02), above, 0.05, 0.5, BodyMotion::Dynamic);
  bool woke = false;
  for (int k = 0; k < 60 && !woke; ++k) {
    world.step();
    woke = !world.asleep(book);
  }
  EXPECT_TRUE(woke);
}

TEST(PhysicsWorld, OnlyDynamicBodiesOfASleepingWorldSleep) {
  PhysicsWorld world;
  Pose p;
  p.position = Eigen::Vector3d(0, 0, kTableTop);
  const std::size_t fixed = world.add(BodyShape::box({0.1, 0.1, 0.1}), p, 1.0, 0.5, BodyMotion::Static);
  EXPECT_THROW(world.sleep(fixed), InvalidArgument);
  EXPECT_THROW(world.sleep(7), InvalidArgument);
  PhysicsWorldParams awake;
  awake.sleepSeconds = 0.0;
  PhysicsWorld never(awake);
  const std::size_t box = never.add(BodyShape::box({0.1, 0.1, 0.1}), p, 1.0, 0.5, BodyMotion::Dynamic);
  EXPECT_THROW(never.sleep(box), InvalidArgument);
}

}  // namespace
}  // namespace loci
