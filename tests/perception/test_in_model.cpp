// The IN model on constructed cases: a ball in a bowl, objects in, half in, beside and
// sunk into an open box of five plates.
#include <gtest/gtest.h>

#include <cmath>

#include "perception/in_model.h"
#include "scene_fixtures.h"

namespace loci {
namespace {

using testing::boxAt;

WorldShape openBox() { return WorldShape::place(testing::openBoxGeometry(), testing::poseAt({0, 0, 0})); }

TEST(InModel, BallInBowlIsHigh) {
  const WorldShape bowl = WorldShape::place(testing::bowlGeometry(), testing::poseAt({0, 0, 0}));
  const WorldShape ball = WorldShape::place(testing::ballGeometry(0.04), testing::poseAt({0, 0, 0.05}));
  const InTerms t = InModel().evaluate(ball, bowl);
  EXPECT_NEAR(t.containment, 1.0, 1e-9);
  EXPECT_NEAR(t.penetration, 1.0, 1e-9);
  EXPECT_GT(t.value, 0.99);
}

TEST(InModel, BallAboveBowlIsLow) {
  const WorldShape bowl = WorldShape::place(testing::bowlGeometry(), testing::poseAt({0, 0, 0}));
  const WorldShape ball = WorldShape::place(testing::ballGeometry(0.04), testing::poseAt({0, 0, 0.3}));
  EXPECT_EQ(InModel().value(ball, bowl), 0.0);
}

TEST(InModel, ObjectInOpenBoxIsHigh) {
  const InTerms t = InModel().evaluate(boxAt({0.1, 0.1, 0.1}, {0.05, 0, 0.06}), openBox());
  EXPECT_NEAR(t.containment, 1.0, 1e-9);
  EXPECT_NEAR(t.signedDistance, 0.0, 1e-12);  // resting on the floor plate
  EXPECT_GT(t.value, 0.99);
}

TEST(InModel, ObjectBesideBoxIsLow) {
  const InTerms t = InModel().evaluate(boxAt({0.1, 0.1, 0.1}, {0.35, 0, 0.05}), openBox());
  EXPECT_EQ(t.containment, 0.0);
  EXPECT_LT(t.value, 0.01);
}

TEST(InModel, HalfOutOfTheTopIsHalfContained) {
  // The hull of the open box ends at z = 0.2; a cube centred there is half inside.
  const InTerms t = InModel().evaluate(boxAt({0.1, 0.1, 0.1}, {0, 0, 0.2}), openBox());
  EXPECT_NEAR(t.containment, 0.5, 1e-9);
  EXPECT_NEAR(t.value, 0.5, 1e-9);
}

TEST(InModel, RaisingTheObjectOutOfTheBoxNeverIncreasesIn) {
  const InModel in;
  double previous = 2.0;
  for (double z = 0.06; z < 0.35; z += 0.03) {
    const double v = in.value(boxAt({0.1, 0.1, 0.1}, {0, 0, z}), openBox());
    const double expected = std::clamp((0.2 - (z - 0.05)) / 0.1, 0.0, 1.0);  // fraction below z = 0.2
    EXPECT_NEAR(v, expected, 1e-9) << z;
    EXPECT_LE(v, previous + 1e-12);
    previous = v;
  }
}

TEST(InModel, SinkingIntoTheFloorPlateIsPenalised) {
  const InModel in;
  // The cube's bottom goes 4 mm into the 10 mm floor plate: the shortest way out is up.
  const InTerms t = in.evaluate(boxAt({0.1, 0.1, 0.1}, {0, 0, 0.056}), openBox());
  EXPECT_NEAR(t.signedDistance, -0.004, 1e-9);
  EXPECT_NEAR(t.penetration, std::exp(-0.004 / in.params().penetrationFalloff), 1e-9);
  EXPECT_NEAR(t.value, t.containment * t.penetration, 1e-12);
  EXPECT_LT(t.value, in.value(boxAt({0.1, 0.1, 0.1}, {0, 0, 0.06}), openBox()));
}

TEST(InModel, CompoundTrajectorCountsEveryPart) {
  // The open box itself, half of its height sticking out of a big container's hull.
  const WorldShape container = boxAt({1, 1, 0.1}, {0, 0, 0.05});
  const WorldShape inner = WorldShape::place(testing::openBoxGeometry(), testing::poseAt({0, 0, 0}));
  // Independent: clip every plate at z = 0.1 in closed form.
  const double t = 0.01, sx = 0.4, sy = 0.3;
  const double floorPlate = sx * sy * t;
  const double wallsBelow = (2 * t * sy + 2 * (sx - 2 * t) * t) * (0.1 - t);
  const double expected = (floorPlate + wallsBelow) / inner.volume();
  EXPECT_NEAR(InModel().containment(inner, container), expected, 1e-9);
}

}  // namespace
}  // namespace loci
