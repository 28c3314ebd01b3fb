// The ON model on constructed cases: a book on a table, flat, tilted, overhanging,
// floating and sunk, leaning on a wall; closed-form checks of the individual terms.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/base/error.h"
#include "perception/on_model.h"
#include "scene_fixtures.h"

namespace loci {
namespace {

using testing::boxAt;

const Eigen::Vector3d kTableSize(1.2, 0.8, 0.05);
const Eigen::Vector3d kTableCentre(0, 0, 0.7);
const double kTableTop = 0.725;
const Eigen::Vector3d kBook(0.2, 0.15, 0.03);

WorldShape table() { return boxAt(kTableSize, kTableCentre); }
WorldShape bookAt(double x, double y, double bottomGap) {
  return boxAt(kBook, {x, y, kTableTop + kBook.z() / 2 + bottomGap});
}

// Book rotated by `angle` about the x axis, placed so its lowest edge touches the table.
WorldShape tiltedBook(double angle) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
  const double lowest = 0.5 * (kBook.y() * std::sin(angle) + kBook.z() * std::cos(angle));
  return boxAt(kBook, {0, 0, kTableTop + lowest}, q);
}

TEST(OnModel, BookFlatOnTableIsHigh) {
  const OnTerms t = OnModel().evaluate(bookAt(0.1, 0.05, 0.0), table());
  EXPECT_NEAR(t.signedDistance, 0.0, 1e-12);
  EXPECT_NEAR(t.distance, 1.0, 1e-9);
  EXPECT_NEAR(t.verticality, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.stability, 1.0);
  EXPECT_GT(t.value, 0.99);
  EXPECT_LT(t.comOffset, 0.0);  // centre of mass well inside the support polygon
}

TEST(OnModel, TiltedBookIsLowerAndFallsWithTheAngle) {
  const OnModel on;
  const double tol = on.params().contact.tolerance;
  const double flat = on.value(bookAt(0, 0, 0), table());
  double previous = flat;
  for (double deg : {5.0, 10.0, 20.0, 40.0}) {
    const double a = deg * M_PI / 180;
    const OnTerms t = on.evaluate(tiltedBook(a), table());
    EXPECT_NEAR(t.signedDistance, 0.0, 1e-9) << deg;
    // Closed form: the centre of mass is 0.075 cos a - 0.015 sin a beyond the lowest edge
    // (horizontally); the contact strip reaches tol / tan a from that edge.
    const double expected = 0.5 * (kBook.y() * std::cos(a) - kBook.z() * std::sin(a)) - tol / std::tan(a);
    EXPECT_NEAR(t.comOffset, expected, 1e-9) << deg;
    EXPECT_NEAR(t.stability, std::exp(-expected / on.params().stabilityFalloff), 1e-9) << deg;
    EXPECT_LT(t.value, 0.6 * flat) << deg;
    // Up to 20 degrees the centre of mass moves further out; beyond, it comes back over
    // the edge (a book at ~79 degrees balances on it), so only the first part is monotone.
    if (deg <= 20.0) {
      EXPECT_LT(t.value, previous) << deg;
    }
    previous = t.value;
  }
}

TEST(OnModel, OverhangLowersOnceTheCentreOfMassLeavesTheContact) {
  const OnModel on;
  const double edge = kTableSize.x() / 2;
  double previous = 2.0;
  for (double f : {0.1, 0.3, 0.45, 0.55, 0.65, 0.8}) {  // fraction of the book beyond the edge
    const double cx = edge - kBook.x() / 2 + f * kBook.x();
    const OnTerms t = on.evaluate(bookAt(cx, 0, 0), table());
    // Support polygon = overlap of book and table top, grown by the contact tolerance.
    const double expectedOffset = cx - (edge + on.params().contact.tolerance);
    if (expectedOffset > 0) {
      EXPECT_NEAR(t.comOffset, expectedOffset, 1e-9) << f;
      EXPECT_NEAR(t.stability, std::exp(-expectedOffset / on.params().stabilityFalloff), 1e-9) << f;
      EXPECT_LT(t.value, previous) << f;
    } else {
      EXPECT_DOUBLE_EQ(t.stability, 1.0) << f;
      EXPECT_LE(t.value, previous) << f;
    }
    previous = t.value;
  }
  EXPECT_LT(previous, 0.1);
}

TEST(OnModel, FloatingBookDecreasesWithTheGap) {
  const OnModel on;
  double previous = 2.0;
  for (double gap : {0.0, 0.002, 0.01, 0.03, 0.1}) {
    const OnTerms t = on.evaluate(bookAt(0, 0, gap), table());
    EXPECT_NEAR(t.signedDistance, gap, 1e-12);
    EXPECT_NEAR(t.distance, std::exp(-gap / on.params().separationFalloff), 1e-9);
    EXPECT_DOUBLE_EQ(t.stability, 1.0);  // the contact zone follows the gap
    EXPECT_LT(t.value, previous) << gap;
    previous = t.value;
  }
  EXPECT_LT(on.value(bookAt(0, 0, 0.05), table()), 0.01);
}

TEST(OnModel, SunkBookDecreasesWithTheDepth) {
  const OnModel on;
  double previous = on.value(bookAt(0, 0, 0), table());
  for (double depth : {0.002, 0.01, 0.02}) {
    const OnTerms t = on.evaluate(bookAt(0, 0, -depth), table());
    EXPECT_NEAR(t.signedDistance, -depth, 1e-12);
    EXPECT_NEAR(t.distance, std::exp(-depth / on.params().penetrationFalloff), 1e-9);
    EXPECT_LT(t.value, previous) << depth;
    previous = t.value;
  }
  EXPECT_LT(previous, 0.05);
}

TEST(OnModel, LeaningOnAWallIsNotSupportFromBelow) {
  const WorldShape wall = boxAt({0.05, 1.0, 1.0}, {0, 0, 0.5});
  const WorldShape book = boxAt({0.03, 0.15, 0.2}, {0.04, 0, 0.5});  // touches the wall's side
  const OnTerms t = OnModel().evaluate(book, wall);
  EXPECT_NEAR(t.signedDistance, 0.0, 1e-12);
  EXPECT_NEAR(t.contactNormal.x(), 1.0, 1e-9);
  EXPECT_NEAR(t.verticality, std::exp(-1.0 / OnParams{}.verticalityFalloff), 1e-9);
  EXPECT_LT(t.value, 0.01);
}

TEST(OnModel, TableOnBookIsLow) {
  // The reversed pair: the normal points down, so verticality kills it.
  EXPECT_LT(OnModel().value(table(), bookAt(0, 0, 0)), 1e-3);
}

TEST(OnModel, BallInBowlIsSupported) {
  const WorldShape bowl = WorldShape::place(testing::bowlGeometry(), testing::poseAt({0, 0, 0}));
  const WorldShape ball = WorldShape::place(testing::ballGeometry(0.04), testing::poseAt({0, 0, 0.05}));
  EXPECT_GT(OnModel().value(ball, bowl), 0.9);
}

TEST(OnModel, BookOnTheFloorOfABoxTouchingAWallIsSupported) {
  // The wall is listed before the floor, and the book touches both: the floor is the
  // support (most upward normal among the equally close parts).
  const double t = 0.01;
  const GeometrySpec box = GeometrySpec::compound(
      {boxCorners({t, 0.3, 0.2}, {0.2 - t / 2, 0, t + 0.1}), boxCorners({0.4, 0.3, t}, {0, 0, t / 2})});
  const WorldShape container = WorldShape::place(box, testing::poseAt({0, 0, 0}));
  const WorldShape book = boxAt({0.2, 0.15, 0.03}, {0.2 - t - 0.1, 0, t + 0.015});
  const OnTerms terms = OnModel().evaluate(book, container);
  EXPECT_NEAR(terms.signedDistance, 0.0, 1e-12);
  EXPECT_NEAR(terms.contactNormal.z(), 1.0, 1e-9);
  EXPECT_GT(terms.value, 0.95);
}

TEST(OnModel, ValuesStayInUnitIntervalOnRandomPoses) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const OnModel on;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const WorldShape a = boxAt({0.2, 0.1, 0.05}, {0.3 * u(rng), 0.3 * u(rng), 0.75 + 0.05 * u(rng)}, q);
    const OnTerms t = on.evaluate(a, table());
    for (double v : {t.distance, t.stability, t.verticality, t.value}) {
      EXPECT_TRUE(std::isfinite(v));
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
}

TEST(OnModel, RejectsNonPositiveFalloffs) {
  OnParams p;
  p.separationFalloff = 0.0;
  EXPECT_THROW(OnModel{p}, InvalidArgument);
  OnParams q;
  q.up = Eigen::Vector3d::Zero();
  EXPECT_THROW(OnModel{q}, InvalidArgument);
}

}  // namespace
}  // namespace loci
