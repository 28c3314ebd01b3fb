// Geometry primitives against closed-form results and independent computations.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "engine/base/error.h"
#include "geometry/chebyshev_center.h"
#include "geometry/convex_polytope.h"
#include "geometry/halfspace_intersection.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"
#include "geometry/geometry_spec.h"

namespace loci {
namespace {

ConvexPolytope box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  return ConvexPolytope::hullOf(boxCorners(size, centre));
}

ConvexPolytope rotatedBox(const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Eigen::Quaterniond& q) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& c : boxCorners(size)) pts.push_back(q * c + centre);
  return ConvexPolytope::hullOf(pts);
}

// Closed-form distance between axis-aligned boxes (Euclidean norm of per-axis gaps).
double aabbDistance(const Eigen::Vector3d& sa, const Eigen::Vector3d& ca, const Eigen::Vector3d& sb,
                    const Eigen::Vector3d& cb) {
  Eigen::Vector3d gap;
  for (int i = 0; i < 3; ++i) gap(i) = std::max(0.0, std::abs(ca(i) - cb(i)) - 0.5 * (sa(i) + sb(i)));
  return gap.norm();
}

TEST(ConvexPolytope, BoxVolumeCentroidAndFacets) {
  const ConvexPolytope b = box({1.2, 0.8, 0.05}, {0.3, -0.2, 0.7});
  EXPECT_NEAR(b.volume(), 1.2 * 0.8 * 0.05, 1e-12);
  EXPECT_NEAR((b.centroid() - Eigen::Vector3d(0.3, -0.2, 0.7)).norm(), 0.0, 1e-12);
  EXPECT_EQ(b.vertices().size(), 8u);
  EXPECT_TRUE(b.contains({0.3, -0.2, 0.7}));
  EXPECT_FALSE(b.contains({0.3, -0.2, 0.8}));
}

TEST(ConvexPolytope, HullDropsInteriorPointsAndTetrahedronVolume) {
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.1, 0.1, 0.1}};
  const ConvexPolytope t = ConvexPolytope::hullOf(pts);
  EXPECT_EQ(t.vertices().size(), 4u);
  EXPECT_NEAR(t.volume(), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR((t.centroid() - Eigen::Vector3d(0.25, 0.25, 0.25)).norm(), 0.0, 1e-12);
}

TEST(ConvexPolytope, RejectsDegenerateInput) {
  EXPECT_THROW(ConvexPolytope::hullOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}), InvalidArgument);
  EXPECT_THROW(ConvexPolytope::hullOf({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}}), InvalidArgument);
  EXPECT_THROW(ConvexPolytope::hullOf(boxCorners({1, 1, 0})), InvalidArgument);
}

TEST(ConvexPolytope, RotatedBoxKeepsVolume) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const ConvexPolytope b = rotatedBox({0.3, 0.2, 0.1}, {1, 2, 3}, q);
  EXPECT_NEAR(b.volume(), 0.006, 1e-12);
  EXPECT_NEAR((b.centroid() - Eigen::Vector3d(1, 2, 3)).norm(), 0.0, 1e-12);
}

TEST(ConvexPolytope, PointQueryAgainstClosedForm) {
  const ConvexPolytope b = box({2, 2, 2});
  EXPECT_NEAR(b.query({0, 0, 0}).signedDistance, -1.0, 1e-12);
  EXPECT_NEAR(b.query({0.5, 0, 0}).signedDistance, -0.5, 1e-12);
  EXPECT_NEAR(b.query({3, 0, 0}).signedDistance, 2.0, 1e-12);
  EXPECT_NEAR(b.query({2, 2, 0}).signedDistance, std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(b.query({2, 2, 2}).signedDistance, std::sqrt(3.0), 1e-12);
  EXPECT_NEAR((b.query({3, 0, 0}).direction - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-12);
}

TEST(SignedDistance, AxisAlignedBoxesMatchClosedFormOnRandomCases) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> size(0.05, 1.0), pos(-1.0, 1.0);
  int separated = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d sa(size(rng), size(rng), size(rng)), sb(size(rng), size(rng), size(rng));
    const Eigen::Vector3d ca(pos(rng), pos(rng), pos(rng)), cb(pos(rng), pos(rng), pos(rng));
    const SignedDistance d = signedDistance(box(sa, ca), box(sb, cb));
    const double expected = aabbDistance(sa, ca, sb, cb);
    if (expected > 0.0) {
      ++separated;
      EXPECT_NEAR(d.distance, expected, 1e-9);
    } else {
      // Overlap: the shortest separating translation of two AABBs is along an axis.
      double depth = std::numeric_limits<double>::infinity();
      for (int i = 0; i < 3; ++i) depth = std::min(depth, 0.5 * (sa(i) + sb(i)) - std::abs(ca(i) - cb(i)));
      EXPECT_NEAR(d.distance, -depth, 1e-9);
    }
  }
  EXPECT_GT(separated, 20);
}

TEST(SignedDistance, NormalPointsFromBToA) {
  const ConvexPolytope table = box({1, 1, 0.1}, {0, 0, 0});
  const ConvexPolytope above = box({0.2, 0.2, 0.2}, {0, 0, 0.2});  // gap 0.05
  const SignedDistance d = signedDistance(above, table);
  EXPECT_NEAR(d.distance, 0.05, 1e-12);
  EXPECT_NEAR((d.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);
  const ConvexPolytope sunk = box({0.2, 0.2, 0.2}, {0, 0, 0.13});  // 0.02 deep
  const SignedDistance s = signedDistance(sunk, table);
  EXPECT_NEAR(s.distance, -0.02, 1e-12);
  EXPECT_NEAR((s.normal - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-9);
}

TEST(SignedDistance, TranslatedQueryEqualsDirectComputation) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));
  const ConvexPolytope a = rotatedBox({0.3, 0.2, 0.1}, Eigen::Vector3d::Zero(), q);
  const ConvexPolytope b = box({0.5, 0.5, 0.5}, {0.1, 0, 0});
  const ConvexPolytope m = minkowskiDifference(a, b);
  for (const Eigen::Vector3d& t : {Eigen::Vector3d(0.6, 0.1, 0), Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(1, 1, 1)}) {
    EXPECT_NEAR(signedDistanceFromDifference(m, t).distance, signedDistance(a.translated(t), b).distance, 1e-12);
  }
}

TEST(Intersection, AxisAlignedBoxesMatchClosedForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> size(0.1, 1.0), pos(-0.5, 0.5);
  int overlapping = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d sa(size(rng), size(rng), size(rng)), sb(size(rng), size(rng), size(rng));
    const Eigen::Vector3d ca(pos(rng), pos(rng), pos(rng)), cb(pos(rng), pos(rng), pos(rng));
    double expected = 1.0;
    for (int i = 0; i < 3; ++i) {
      const double lo = std::max(ca(i) - sa(i) / 2, cb(i) - sb(i) / 2), hi = std::min(ca(i) + sa(i) / 2, cb(i) + sb(i) / 2);
      expected *= std::max(0.0, hi - lo);
    }
    if (expected > 0.0) ++overlapping;
    EXPECT_NEAR(intersectionVolume(box(sa, ca), box(sb, cb)), expected, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(overlapping, 30);
}

TEST(Intersection, HalfInsideBoxHasHalfItsVolumeInside) {
  const ConvexPolytope container = box({1, 1, 1});
  const ConvexPolytope half = box({0.2, 0.2, 0.2}, {0.5, 0, 0});
  EXPECT_NEAR(intersectionVolume(half, container) / half.volume(), 0.5, 1e-9);
}

TEST(Intersection, RotatedBoxesAgreeWithMonteCarlo) {
  // Independent estimate: the fraction of uniform samples of A that lie in B.
  const Eigen::Quaterniond qa(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0, 1).normalized()));
  const Eigen::Quaterniond qb(Eigen::AngleAxisd(-0.3, Eigen::Vector3d(0, 1, 2).normalized()));
  const Eigen::Vector3d sa(0.4, 0.3, 0.2);
  const ConvexPolytope a = rotatedBox(sa, {0.1, 0, 0}, qa);
  const ConvexPolytope b = rotatedBox({0.35, 0.5, 0.3}, {-0.05, 0.05, 0.02}, qb);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  const int n = 200000;
  int inside = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d local(u(rng) * sa.x(), u(rng) * sa.y(), u(rng) * sa.z());
    if (b.contains(qa * local + Eigen::Vector3d(0.1, 0, 0), 0.0)) ++inside;
  }
  const double mc = static_cast<double>(inside) / n;
  const double exact = intersectionVolume(a, b) / a.volume();
  EXPECT_GT(mc, 0.05);
  EXPECT_NEAR(exact, mc, 0.005);  // ~4 standard errors
}

TEST(Intersection, DisjointAndTouchingGiveZero) {
  EXPECT_EQ(intersectionVolume(box({1, 1, 1}), box({1, 1, 1}, {2, 0, 0})), 0.0);
  EXPECT_EQ(intersectionVolume(box({1, 1, 1}), box({1, 1, 1}, {1, 0, 0})), 0.0);
}

TEST(Chebyshev, UnitCubeCentre) {
  const ConvexPolytope b = box({2, 1, 4}, {1, 1, 1});
  const ChebyshevBall c = chebyshevCenter(b.planes(), b.lower(), b.upper());
  EXPECT_NEAR(c.radius, 0.5, 1e-6);
  EXPECT_NEAR(c.center.y(), 1.0, 1e-6);
}

TEST(WorldShape, CompoundVolumeCentreAndHull) {
  // Open box: a 1 x 1 floor plate and four 0.1-thick walls, 0.5 high.
  std::vector<std::vector<Eigen::Vector3d>> parts = {
      boxCorners({1, 1, 0.1}, {0, 0, 0.05}),     boxCorners({0.1, 1, 0.5}, {0.45, 0, 0.35}),
      boxCorners({0.1, 1, 0.5}, {-0.45, 0, 0.35}), boxCorners({0.8, 0.1, 0.5}, {0, 0.45, 0.35}),
      boxCorners({0.8, 0.1, 0.5}, {0, -0.45, 0.35})};
  const WorldShape s = WorldShape::place(GeometrySpec::compound(parts), Pose{});
  const double expected = 0.1 + 2 * 0.05 + 2 * 0.04;
  EXPECT_NEAR(s.volume(), expected, 1e-12);
  EXPECT_NEAR(s.hull().volume(), 0.6, 1e-12);
  const double zc = (0.1 * 0.05 + 0.18 * 0.35) / expected;
  EXPECT_NEAR((s.centreOfMass() - Eigen::Vector3d(0, 0, zc)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace loci
