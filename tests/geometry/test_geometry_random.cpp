// Geometry on seeded random convex polytopes, against independent computations:
// brute-force feature distances, Monte Carlo volumes, and the defining property of the
// penetration depth (the shortest separating translation).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "geometry/convex_polytope.h"
#include "geometry/halfspace_intersection.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"

namespace loci {
namespace {

ConvexPolytope randomPolytope(std::mt19937& rng, const Eigen::Vector3d& centre, double scale, int n = 12) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) pts.push_back(centre + scale * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  return ConvexPolytope::hullOf(pts);
}

double segmentSegmentDistance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1, const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& q2) {
  // Dense sampling of one segment against the exact point-segment distance: independent
  // of the triangle code and accurate enough for the tolerance used below.
  auto pointSeg = [](const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const Eigen::Vector3d ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
  };
  double best = std::numeric_limits<double>::infinity();
  const int steps = 400;
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    best = std::min(best, pointSeg(p1 + s * (q1 - p1), p2, q2));
  }
  return best;
}

// Brute force over features: vertex-face (by projection onto planes), edge-edge.
double bruteForceDistance(const ConvexPolytope& a, const ConvexPolytope& b) {
  double best = std::numeric_limits<double>::infinity();
  auto vertexToPolytope = [](const Eigen::Vector3d& p, const ConvexPolytope& poly) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& t : poly.triangles()) d = std::min(d, (p - closestPointOnTriangle(p, t[0], t[1], t[2])).norm());
    return d;
  };
  for (const auto& v : a.vertices()) best = std::min(best, vertexToPolytope(v, b));
  for (const auto& v : b.vertices()) best = std::min(best, vertexToPolytope(v, a));
  for (const auto& ta : a.triangles())
    for (const auto& tb : b.triangles())
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          best = std::min(best, segmentSegmentDistance(ta[i], ta[(i + 1) % 3], tb[j], tb[(j + 1) % 3]));
  return best;
}

TEST(RandomGeometry, SeparationMatchesBruteForceFeatureDistance) {
  std::mt19937 rng(21);
  int separated = 0;
  for (int trial = 0; trial < 8; ++trial) {
    const ConvexPolytope a = randomPolytope(rng, {0, 0, 0}, 0.1, 8);
    const ConvexPolytope b = randomPolytope(rng, {0.5, 0.1 * trial - 0.3, 0.05}, 0.1, 8);
    const SignedDistance d = signedDistance(a, b);
    if (d.distance <= 0.0) continue;
    ++separated;
    EXPECT_NEAR(d.distance, bruteForceDistance(a, b), 2e-4) << trial;
  }
  EXPECT_GE(separated, 4);
}

TEST(RandomGeometry, PenetrationDepthIsTheShortestSeparatingTranslation) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int overlapping = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const ConvexPolytope a = randomPolytope(rng, {0.05 * u(rng), 0.05 * u(rng), 0}, 0.1);
    const ConvexPolytope b = randomPolytope(rng, {0, 0, 0.05 * u(rng)}, 0.1);
    const SignedDistance d = signedDistance(a, b);
    if (d.distance >= 0.0) continue;
    ++overlapping;
    const double depth = -d.distance;
    // Moving A along the normal by the depth separates it (just touching) ...
    EXPECT_NEAR(signedDistance(a.translated((depth + 1e-3) * d.normal), b).distance, 1e-3, 1e-9);
    EXPECT_LT(signedDistance(a.translated((depth - 1e-3) * d.normal), b).distance, 0.0);
    // ... and no other direction does it with a shorter move.
    for (int k = 0; k < 20; ++k) {
      const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      EXPECT_LT(signedDistance(a.translated((depth - 1e-3) * dir), b).distance, 1e-12);
    }
  }
  EXPECT_GT(overlapping, 10);
}

TEST(RandomGeometry, IntersectionVolumeAgreesWithMonteCarlo) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 4; ++trial) {
    const ConvexPolytope a = randomPolytope(rng, {0, 0, 0}, 0.1);
    const ConvexPolytope b = randomPolytope(rng, {0.08, 0.02, 0}, 0.1);
    // Uniform samples in A's bounding box, counted inside A and inside both.
    const Eigen::Vector3d lo = a.lower(), span = a.upper() - a.lower();
    const int n = 100000;
    int inA = 0, inBoth = 0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p = lo + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(span);
      if (!a.contains(p, 0.0)) continue;
      ++inA;
      if (b.contains(p, 0.0)) ++inBoth;
    }
    const double boxVolume = span.prod();
    EXPECT_NEAR(a.volume(), boxVolume * inA / n, 0.02 * a.volume()) << trial;
    const double mcFraction = static_cast<double>(inBoth) / inA;
    EXPECT_NEAR(intersectionVolume(a, b) / a.volume(), mcFraction, 0.01) << trial;
  }
}

TEST(RandomGeometry, IntersectionIsSymmetricAndBoundedByBoth) {
  std::mt19937 rng(13);
  for (int trial = 0; trial < 20; ++trial) {
    const ConvexPolytope a = randomPolytope(rng, {0, 0, 0}, 0.1);
    const ConvexPolytope b = randomPolytope(rng, {0.1, 0, 0}, 0.1);
    const double ab = intersectionVolume(a, b), ba = intersectionVolume(b, a);
    EXPECT_NEAR(ab, ba, 1e-9);
    EXPECT_LE(ab, std::min(a.volume(), b.volume()) + 1e-12);
    EXPECT_NEAR(intersectionVolume(a, a), a.volume(), 1e-9);
  }
}

// The pruned nearest pair of parts is the first minimum of all pair distances: random
// compounds of 1 to 6 parts, near each other, apart, and overlapping.
TEST(GeometryRandom, NearestPartsIsTheFirstMinimumOfAllPairs) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  std::uniform_int_distribution<int> parts(1, 6);
  // Parts spread `spread` around `at`: 0.3 mostly apart, 0.05 mostly overlapping.
  const auto compound = [&](const Eigen::Vector3d& at, double spread) {
    std::vector<ConvexPolytope> ps;
    for (int i = parts(rng); i > 0; --i)
      ps.push_back(randomPolytope(rng, at + spread / 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng)), 0.05, 6));
    return WorldShape(ps);
  };
  std::size_t overlapping = 0;
  std::size_t several = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double spread = trial % 2 ? 0.3 : 0.05;
    const WorldShape a = compound(Eigen::Vector3d::Zero(), spread);
    const WorldShape b = compound(Eigen::Vector3d(0.05 * (trial % 10), 0, 0), spread);
    const std::vector<SignedDistance> all = partDistances(a, b);
    std::size_t first = 0;
    for (std::size_t k = 1; k < all.size(); ++k)
      if (all[k].distance < all[first].distance) first = k;
    const NearestParts n = nearestParts(a, b);
    ASSERT_EQ(n.index, first) << "trial " << trial;
    EXPECT_EQ(n.distance.distance, all[first].distance);
    EXPECT_EQ(n.distance.normal, all[first].normal);
    EXPECT_EQ(shapeDistance(a, b).distance, all[first].distance);
    several += all.size() > 1 ? 1 : 0;
    overlapping += all[first].distance < 0 ? 1 : 0;
  }
  EXPECT_GT(several, 20u);      // most trials had several pairs to choose from
  EXPECT_GT(overlapping, 10u);  // and many an overlap, where a box gap bounds nothing
}

}  // namespace
}  // namespace loci
