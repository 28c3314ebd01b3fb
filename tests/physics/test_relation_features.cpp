// The 93 relation features on constructed pairs against hand-computed values.
#include <gtest/gtest.h>

#include <numbers>

#include "perception/relation_features.h"
#include "tests/physics/physics_fixtures.h"

namespace loci {
namespace {

// Feature i (1-based, as in docs/physics.md).
double at(const RelationFeatures::Vector& f, int i) { return f(i - 1); }

RelationFeatures::Vector featuresOf(const TableScene& s, std::size_t o, std::size_t l) {
  const RelationFeatures rf;
  return rf.compute(rf.prepare(s.bodies[o].shape.geometry(), s.bodies[o].pose),
                    rf.prepare(s.bodies[l].shape.geometry(), s.bodies[l].pose));
}

TEST(RelationFeatures, BookOnTable) {
  const auto f = featuresOf(testing::bookOnTable(), 1, 0);
  const double top = testing::kTableTop;
  // Pose of o: its centroid 2 cm above the table top and the identity rotation.
  EXPECT_NEAR(at(f, 1), 0.0, 1e-12);
  EXPECT_NEAR(at(f, 3), top + 0.02, 1e-12);
  for (int i = 0; i < 9; ++i) EXPECT_NEAR(at(f, 4 + i), i % 4 == 0 ? 1.0 : 0.0, 1e-12) << "feature " << 4 + i;
  // r_o - r_o': the table's centroid is 2.5 cm below its top, straight under the book.
  EXPECT_NEAR(at(f, 27), 0.045, 1e-12);
  EXPECT_NEAR(at(f, 28), 0.045, 1e-12);  // r
  EXPECT_NEAR(at(f, 30), 0.0, 1e-12);    // theta: straight up
  EXPECT_NEAR(at(f, 31), 0.0, 1e-12);    // rho
  EXPECT_NEAR(at(f, 33), 0.045, 1e-12);
  // Touching: no separation, the normal from the table up to the book.
  EXPECT_NEAR(at(f, 40), 0.0, 1e-9);
  EXPECT_NEAR(at(f, 43), 1.0, 1e-9);
  EXPECT_NEAR(at(f, 45), 0.0, 1e-6);  // theta of the normal
  // The patches are the book's footprint, 20 x 15 cm, on both; facing down on the book,
  // up on the table, opposed.
  EXPECT_NEAR(at(f, 46), 0.03, 1e-9);
  EXPECT_NEAR(at(f, 47), 0.03, 1e-9);
  EXPECT_NEAR(at(f, 48), -1.0, 1e-9);
  EXPECT_NEAR(at(f, 49), 1.0, 1e-9);
  EXPECT_NEAR(at(f, 62), -1.0, 1e-9);
  // AVS from the footprint to the book's centroid: every point is 2 cm below it.
  EXPECT_NEAR(at(f, 52), 0.02, 1e-9);
  EXPECT_NEAR(at(f, 50), 0.0, 5e-3);
  EXPECT_NEAR(at(f, 51), 0.0, 5e-3);
  // AVS from the table's volume: upwards, towards the book.
  EXPECT_GT(at(f, 36), 0.02);
  EXPECT_LT(at(f, 39), 0.1);
  // The contact point c is the footprint's centre, on the table top.
  EXPECT_NEAR(at(f, 65), 0.02, 1e-9);    // r_o - c
  EXPECT_NEAR(at(f, 74), -0.025, 1e-9);  // r_o' - c
  EXPECT_NEAR(at(f, 77), std::numbers::pi, 1e-9);
  EXPECT_NEAR(at(f, 81), 0.0, 1e-9);  // no containment
  // Vector sums area * (r_o - point): 0.03 m^2 times 2 cm up.
  EXPECT_NEAR(at(f, 84), 0.0006, 1e-9);
  EXPECT_NEAR(at(f, 90), 0.0006, 1e-9);
  EXPECT_NEAR(at(f, 82), 0.0, 1e-9);
}

TEST(RelationFeatures, BoxBesideBox) {
  const auto f = featuresOf(testing::boxBesideBox(), 1, 2);
  EXPECT_NEAR(at(f, 25), -0.3, 1e-12);
  EXPECT_NEAR(at(f, 29), std::numbers::pi, 1e-12);  // phi of (-0.3, 0, 0)
  EXPECT_NEAR(at(f, 30), 0.5 * std::numbers::pi, 1e-12);
  EXPECT_NEAR(at(f, 33), 0.3, 1e-12);
  EXPECT_NEAR(at(f, 40), 0.22, 1e-9);  // the gap between the faces
  EXPECT_NEAR(at(f, 41), -1.0, 1e-9);  // from o' (at +x) towards o
  EXPECT_NEAR(at(f, 46), 0.0, 1e-12);
  EXPECT_NEAR(at(f, 47), 0.0, 1e-12);
  EXPECT_NEAR(at(f, 63), -0.15, 1e-9);  // c midway between the boxes
  EXPECT_NEAR(at(f, 81), 0.0, 1e-12);
  // No patches: zero vector sums (whose polar angle is pi / 2 by convention).
  for (int i = 82; i <= 93; ++i)
    EXPECT_NEAR(at(f, i), i == 87 || i == 93 ? 0.5 * std::numbers::pi : 0.0, 1e-12) << "feature " << i;
}

TEST(RelationFeatures, BallInCupIsContained) {
  const TableScene s = testing::ballInCup();
  const auto in = featuresOf(s, 2, 1);
  EXPECT_GT(at(in, 81), 0.99);
  EXPECT_NEAR(at(in, 40), 0.0, 2e-3);  // resting on the floor (faceted ball: within 2%)
  const auto out = featuresOf(s, 1, 2);
  EXPECT_LT(at(out, 81), 0.2);
  EXPECT_GT(at(in, 48), -1.0 - 1e-9);  // a mean of unit z components
  EXPECT_LT(at(in, 48), 0.0);           // the ball touches the floor from above
}

TEST(RelationFeatures, NamesAndGroupsCoverEveryIndexOnce) {
  std::size_t next = 1;
  for (const auto& g : RelationFeatures::groups()) {
    EXPECT_EQ(g.first, next) << g.name;
    next += g.count;
  }
  EXPECT_EQ(next, RelationFeatures::kCount + 1);
  const auto& n = RelationFeatures::names();
  EXPECT_EQ(n[0], "o.r.x");
  EXPECT_EQ(n[80], "containment");
  for (const auto& s : n) EXPECT_FALSE(s.empty());
}

}  // namespace
}  // namespace loci
