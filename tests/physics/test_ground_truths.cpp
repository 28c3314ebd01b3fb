// The five ground truths (eqs. 1-5) on hand-built scenes whose answers are known.
#include <gtest/gtest.h>

#include "physics/causal_support.h"
#include "physics/constraint.h"
#include "physics/location_control.h"
#include "physics/protection.h"
#include "physics/support_force.h"
#include "tests/physics/physics_fixtures.h"

namespace loci {
namespace {

using testing::ballInCup;
using testing::bookOnTable;
using testing::boxBesideBox;
using testing::stackOfTwo;

constexpr std::size_t kTable = 0;

TEST(SupportForce, BookOnTableIsHeldByTheTableAlone) {
  const TruthMatrix f = SupportForce().run(bookOnTable());
  EXPECT_NEAR(f(1, kTable), 1.0, 1e-6);
  EXPECT_EQ(f(kTable, 1), 0.0);  // nothing supports the fixed table
}

TEST(SupportForce, StackSharesAreThoseOfTheBodyBelow) {
  const TruthMatrix f = SupportForce().run(stackOfTwo());
  EXPECT_NEAR(f(2, 1), 1.0, 1e-3);     // the top cube rests on the lower one only
  EXPECT_NEAR(f(2, kTable), 0.0, 1e-3);
  EXPECT_NEAR(f(1, kTable), 1.0, 1e-3);  // the lower one is pushed up by the table only
  EXPECT_NEAR(f(1, 2), 0.0, 1e-3);
  // Each row is a share: it sums to one for a supported body.
  EXPECT_NEAR(f.row(1).sum(), 1.0, 1e-9);
  EXPECT_NEAR(f.row(2).sum(), 1.0, 1e-9);
}

TEST(SupportForce, ApartBodiesGiveEachOtherNoForce) {
  const TruthMatrix f = SupportForce().run(boxBesideBox());
  EXPECT_EQ(f(1, 2), 0.0);
  EXPECT_EQ(f(2, 1), 0.0);
  EXPECT_NEAR(f(1, kTable), 1.0, 1e-6);
  EXPECT_NEAR(f(2, kTable), 1.0, 1e-6);
}

TEST(CausalSupport, RemovingTheSupportMovesWhatItHeld) {
  const TruthMatrix s = CausalSupport().run(stackOfTwo());
  EXPECT_EQ(s(2, 1), 1.0);  // remove the lower cube: the top one falls
  EXPECT_EQ(s(1, 2), 0.0);  // remove the top one: the lower one stays
  EXPECT_EQ(s(1, kTable), 1.0);
  EXPECT_EQ(s(2, kTable), 1.0);
  const TruthMatrix book = CausalSupport().run(bookOnTable());
  EXPECT_EQ(book(1, kTable), 1.0);
  const TruthMatrix apart = CausalSupport().run(boxBesideBox());
  EXPECT_EQ(apart(1, 2), 0.0);
  EXPECT_EQ(apart(2, 1), 0.0);
}

TEST(CausalSupport, BallInCupNeedsTheCupButNotTheOtherWayRound) {
  const TruthMatrix s = CausalSupport().run(ballInCup());
  EXPECT_EQ(s(2, 1), 1.0);
  EXPECT_EQ(s(1, 2), 0.0);
}

TEST(LocationControl, MinimumJerkProfile) {
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerk(0.0), 0.0);
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerk(1.0), 1.0);
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerkRate(0.0), 0.0);
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerkRate(1.0), 0.0);
  EXPECT_DOUBLE_EQ(LocationControl::minimumJerkRate(0.5), 1.875);  // 30/16
  // The rate is the derivative of the profile.
  for (double t : {0.1, 0.3, 0.7, 0.9})
    EXPECT_NEAR((LocationControl::minimumJerk(t + 1e-6) - LocationControl::minimumJerk(t - 1e-6)) / 2e-6,
                LocationControl::minimumJerkRate(t), 1e-6);
}

TEST(LocationControl, WhatRestsOnAMoverFollowsIt) {
  SeededRandom rng(3);
  const TruthMatrix l = LocationControl().run(stackOfTwo(), rng);
  EXPECT_GE(l(2, 1), 0.8);  // the top cube rides on the lower one
  EXPECT_GE(l(1, kTable), 0.8);
  EXPECT_GE(l(2, kTable), 0.8);
  EXPECT_LE(l(1, 2), 0.2);  // sliding the top cube does not carry the lower one
}

TEST(LocationControl, ApartBodiesDoNotFollowEachOther) {
  SeededRandom rng(4);
  const TruthMatrix l = LocationControl().run(boxBesideBox(), rng);
  EXPECT_EQ(l(1, 2), 0.0);
  EXPECT_EQ(l(2, 1), 0.0);
}

TEST(LocationControl, ABallInALiftedCupGoesUpWithIt) {
  // Lifted straight up, the cup carries the ball; moved sideways, the ball rolls and
  // lags behind the cup by more than the threshold for most of the move.
  const TableScene s = ballInCup();
  const LocationControl loc;
  EXPECT_TRUE(loc.trial(s, 1, Eigen::Vector3d::UnitZ(), {})[2]);
  EXPECT_FALSE(loc.trial(s, 1, Eigen::Vector3d::UnitX(), {})[2]);
  // A book slid sideways by the table rides on it (friction 0.6 exceeds the push).
  EXPECT_TRUE(loc.trial(bookOnTable(), kTable, Eigen::Vector3d::UnitX(), {})[1]);
  EXPECT_FALSE(loc.trial(s, 2, Eigen::Vector3d::UnitZ(), {})[1]);  // lifting the ball leaves the cup
}

TEST(Protection, TheCupShieldsTheBallFromMostThrows) {
  SeededRandom rng(6);
  const TruthMatrix p = Protection().run(ballInCup(), rng);
  EXPECT_GE(p(2, 1), 0.3);
  // Nothing shields a box from a box 30 cm away much.
  SeededRandom rng2(7);
  const TruthMatrix apart = Protection().run(boxBesideBox(), rng2);
  EXPECT_LE(apart(1, 2), 0.2);
  EXPECT_LT(apart(1, 2), p(2, 1));
}

TEST(Protection, AThrowAtAnUnshieldedBodyHitsIt) {
  // Only the ball and the cup are in the world: a throw straight down at the ball's top
  // meets the ball, one at its side through the wall meets the cup first.
  const TableScene s = ballInCup();
  const Protection pro;
  const Eigen::Vector3d top = s.bodies[2].pose.position + Eigen::Vector3d(0, 0, 0.03);
  EXPECT_FALSE(pro.trial(s, 2, 1, top, Eigen::Vector3d::UnitZ(), 0.2, {}));
  const Eigen::Vector3d side = s.bodies[2].pose.position + Eigen::Vector3d(0.03, 0, 0);
  EXPECT_TRUE(pro.trial(s, 2, 1, side, Eigen::Vector3d(1, 0, 0.05).normalized(), 0.2, {}));
}

TEST(Constraint, TheCupHoldsTheBallInAndTheTableHoldsNothingIn) {
  SeededRandom rng(8);
  const TruthMatrix c = Constraint().run(ballInCup(), rng);
  EXPECT_GE(c(2, 1), 0.8);  // pushed, the ball stays in; without the cup it leaves
  SeededRandom rng2(9);
  const TruthMatrix book = Constraint().run(bookOnTable(), rng2);
  EXPECT_EQ(book(1, kTable), 0.0);  // pushed with its weight, the book slides away
  SeededRandom rng3(10);
  const TruthMatrix apart = Constraint().run(boxBesideBox(), rng3);
  EXPECT_LE(apart(1, 2), 0.2);
}

TEST(GroundTruths, RepeatWithTheSameSeed) {
  const TableScene s = stackOfTwo();
  SeededRandom a(11), b(11);
  EXPECT_EQ(LocationControl().run(s, a), LocationControl().run(s, b));
  SeededRandom c(12), d(12);
  const TruthMatrix x = Constraint().run(s, c), y = Constraint().run(s, d);
  EXPECT_EQ(x, y);
  EXPECT_EQ(SupportForce().run(s), SupportForce().run(s));
}

// A random scene of 6 objects dropped and settled (seeded).
TableScene settledRandomScene(std::uint64_t seed) {
  TableSceneParams p;
  p.minObjects = p.maxObjects = 6;
  SeededRandom rng(seed);
  TableScene s = TableScene::randomBodies(rng, p);
  s.settle(rng, p);
  return s;
}

// Stopping once every outcome is decided, or once everything sleeps, is speed only:
// the values are exactly those of the full runs.
TEST(GroundTruths, EarlyStopsChangeNoValue) {
  const TableScene s = settledRandomScene(5);
  ASSERT_TRUE(s.settled);
  LocationControlParams full;
  full.stopWhenDecided = false;
  full.trials = 3;
  LocationControlParams fast = full;
  fast.stopWhenDecided = true;
  SeededRandom a(21), b(21);
  EXPECT_EQ(LocationControl(fast).run(s, a), LocationControl(full).run(s, b));
  for (const TableScene& scene : {s, stackOfTwo(), ballInCup()}) {
    CausalSupportParams slow;
    slow.stopWhenAsleep = false;
    EXPECT_EQ(CausalSupport().run(scene), CausalSupport(slow).run(scene));
  }
}

// Starting the settled scene asleep keeps the known answers (the tests above run with
// it); without it every body starts awake, and the answers are the same.
TEST(GroundTruths, AwakeStartGivesTheSameKnownAnswers) {
  ConstraintParams awake;
  awake.startAsleep = false;
  SeededRandom rng(3);
  const TruthMatrix c = Constraint(awake).run(ballInCup(), rng);
  EXPECT_GE(c(2, 1), 0.8);
  LocationControlParams lawake;
  lawake.startAsleep = false;
  const LocationControl loc(lawake);
  EXPECT_TRUE(loc.trial(ballInCup(), 1, Eigen::Vector3d::UnitZ(), {})[2]);
  EXPECT_FALSE(loc.trial(ballInCup(), 1, Eigen::Vector3d::UnitX(), {})[2]);
}

}  // namespace
}  // namespace loci
