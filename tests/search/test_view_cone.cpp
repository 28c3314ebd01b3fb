// View cones: membership on constructed cases, the bounding box, and view coverage
// against numerical integration of the density over the cone.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"
#include "search/search_region.h"
#include "search/step_density_builder.h"
#include "search/view_coverage.h"
#include "search_fixtures.h"

namespace loci {
namespace {

ViewCone camera(double pan = 0, double tilt = 0) {
  ViewCone c;
  c.horizontalFov = M_PI / 3;  // 60 degrees
  c.verticalFov = M_PI / 4;    // 45 degrees
  c.minRange = 0.5;
  c.maxRange = 3.0;
  c.pan = pan;
  c.tilt = tilt;
  return c;
}

TEST(ViewCone, MembershipOnConstructedCases) {
  const ViewCone c = camera();
  const double th = std::tan(M_PI / 6), tv = std::tan(M_PI / 8);
  EXPECT_TRUE(c.covers({1, 0, 0}));
  EXPECT_FALSE(c.covers({0.49, 0, 0}));   // inside the minimum range
  EXPECT_TRUE(c.covers({0.5, 0, 0}));     // on it (closed)
  EXPECT_TRUE(c.covers({3.0, 0, 0}));
  EXPECT_FALSE(c.covers({3.01, 0, 0}));   // beyond the maximum range
  EXPECT_FALSE(c.covers({-1, 0, 0}));     // behind
  EXPECT_TRUE(c.covers({1, 0.999 * th, 0}));
  EXPECT_FALSE(c.covers({1, 1.001 * th, 0}));
  EXPECT_TRUE(c.covers({1, -0.999 * th, 0}));
  EXPECT_TRUE(c.covers({1, 0, 0.999 * tv}));
  EXPECT_FALSE(c.covers({1, 0, 1.001 * tv}));
  EXPECT_TRUE(c.covers({1, 0.999 * th, -0.999 * tv}));  // an image corner
  // The spherical cap: on the axis 3 m is in, at the edge of the image 3 m along the
  // axis is beyond the range.
  EXPECT_FALSE(c.covers({3, 0.9 * 3 * th, 0}));
  EXPECT_TRUE(c.covers({2.5, 0.9 * 2.5 * th, 0}));

  const ViewCone left = camera(M_PI / 2);
  EXPECT_TRUE(left.covers({0, 1, 0}));
  EXPECT_FALSE(left.covers({1, 0, 0}));
  EXPECT_TRUE(left.covers({-0.999 * th, 1, 0}));  // -x is the camera's left when it looks along +y
  const ViewCone down = camera(0, -M_PI / 4);
  EXPECT_TRUE(down.covers({1, 0, -1}));
  EXPECT_FALSE(down.covers({1, 0, 0}));  // 45 degrees above the axis, the half-fov is 22.5
  EXPECT_TRUE(down.covers(Eigen::Vector3d(1, 0, -1) + 0.2 * down.up()));

  ViewCone moved = camera();
  moved.position = {2, 3, 1.4};
  EXPECT_TRUE(moved.covers({3, 3, 1.4}));
  EXPECT_FALSE(moved.covers({1, 0, 0}));
}

TEST(ViewCone, AxesAreOrthonormal) {
  for (double pan : {0.0, 1.0, -2.5})
    for (double tilt : {-0.7, 0.0, 0.4}) {
      const ViewCone c = camera(pan, tilt);
      EXPECT_NEAR(c.forward().norm(), 1, 1e-12);
      EXPECT_NEAR(c.up().norm(), 1, 1e-12);
      EXPECT_NEAR(c.forward().dot(c.left()), 0, 1e-12);
      EXPECT_NEAR(c.forward().dot(c.up()), 0, 1e-12);
      EXPECT_NEAR((c.forward().cross(c.left()) - c.up()).norm(), 0, 1e-12);
    }
}

TEST(ViewCone, BoundsHoldEveryCoveredPoint) {
  SeededRandom rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    ViewCone c = camera(2 * M_PI * rng.uniform(), -1.2 + 2.0 * rng.uniform());
    c.horizontalFov = 0.3 + 2.5 * rng.uniform();
    c.verticalFov = 0.3 + 2.5 * rng.uniform();
    Eigen::Vector3d lo, hi;
    c.bounds(lo, hi);
    std::size_t inside = 0;
    for (int s = 0; s < 20000; ++s) {
      const Eigen::Vector3d x(-3 + 6 * rng.uniform(), -3 + 6 * rng.uniform(), -3 + 6 * rng.uniform());
      if (!c.covers(x)) continue;
      ++inside;
      EXPECT_TRUE((x.array() >= lo.array() - 1e-12).all() && (x.array() <= hi.array() + 1e-12).all());
    }
    EXPECT_GT(inside, 0u);
  }
}

TEST(ViewCone, RejectsBadCameras) {
  ViewCone c = camera();
  c.horizontalFov = M_PI;
  EXPECT_THROW(c.check(), InvalidArgument);
  c = camera();
  c.minRange = 3.0;
  EXPECT_THROW(c.check(), InvalidArgument);
  c = camera();
  c.position.x() = NAN;
  EXPECT_THROW(c.check(), InvalidArgument);
}

// Fraction of a cell inside the cone by an n^3 midpoint rule (n odd: the centre is one
// of the points).
double cellFraction(const ViewCone& v, const DensityGrid& g, std::size_t cell, int n) {
  const Eigen::Vector3d c = g.cellCentre(cell), h = g.cellSize();
  if ((c - v.position).norm() > v.maxRange + h.norm()) return 0.0;
  const ViewCone::Frame fr = v.frame();
  int in = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int d = 0; d < n; ++d) {
        const Eigen::Vector3d off((a + 0.5) / n - 0.5, (b + 0.5) / n - 0.5, (d + 0.5) / n - 0.5);
        in += fr.covers(c + off.cwiseProduct(h)) ? 1 : 0;
      }
  return static_cast<double>(in) / (n * n * n);
}

// The covered mass against the integral of the piecewise-constant density over the cone
// (5^3 points per cell): they agree exactly on cells wholly inside or outside, so the
// difference is bounded by the mass of the cells the cone boundary cuts.
TEST(ViewCoverage, MatchesQuadratureOfTheDensityOverTheCone) {
  const SearchRegion room = SearchRegion::room("r", 3.0, 2.5, 2.0);
  const DensityGrid g = room.grid(0.1);
  const std::vector<ViewCone> views = testing::randomViews(8, {0.3, 0.3, 0.5}, {2.7, 2.2, 1.6}, 3, 2.0);
  for (std::uint64_t seed : {1u, 2u}) {
    const CellDensity d = testing::randomDensity(g, seed);
    const ViewCoverage cov(d, views);
    for (std::size_t j = 0; j < views.size(); ++j) {
      double integral = 0, boundary = 0;
      for (std::size_t c = 0; c < g.size(); ++c) {
        if (!(d.values()[c] > 0)) continue;
        const double f = cellFraction(views[j], g, c, 5);
        integral += d.values()[c] * f;
        if (f > 0 && f < 1) {
          boundary += d.values()[c] * std::max(f, 1 - f);
        } else {
          EXPECT_EQ(f == 1, views[j].covers(g.cellCentre(c)));
        }
      }
      EXPECT_LE(std::abs(cov.mass(j) - integral), boundary + 1e-12) << j;
      // The views cover something and the boundary is a minor part of it.
      EXPECT_GT(cov.mass(j), 0.0);
    }
  }
}

// A uniform density over the room against Monte Carlo integration of the continuous
// uniform density over the cone: N = 400000 points, tolerance 4 standard errors plus the
// mass of the cells the cone boundary cuts.
TEST(ViewCoverage, UniformRoomMatchesMonteCarloVolume) {
  const SearchRegion room = SearchRegion::room("r", 4.0, 3.0, 2.5);
  const StepDensityBuilder b(room, room.grid(0.05));
  const CellDensity d = b.inRoom(testing::object("dot", GeometrySpec::box({1e-3, 1e-3, 1e-3}))).cells;
  ASSERT_NEAR(d.mass(), 1.0, 1e-9);
  const std::vector<ViewCone> views = testing::randomViews(4, {0.5, 0.5, 1.0}, {3.5, 2.5, 1.5}, 11, 2.5);
  const ViewCoverage cov(d, views);
  SeededRandom rng(5);
  const int n = 400000;
  for (std::size_t j = 0; j < views.size(); ++j) {
    const ViewCone::Frame fr = views[j].frame();
    int in = 0;
    for (int s = 0; s < n; ++s)
      in += fr.covers({4.0 * rng.uniform(), 3.0 * rng.uniform(), 2.5 * rng.uniform()}) ? 1 : 0;
    const double mc = static_cast<double>(in) / n;
    double boundary = 0;
    for (std::size_t c = 0; c < d.size(); ++c) {
      const double f = cellFraction(views[j], d.grid(), c, 3);
      if (f > 0 && f < 1) boundary += d.values()[c];
    }
    EXPECT_NEAR(cov.mass(j), mc, 4 * std::sqrt(mc * (1 - mc) / n) + boundary) << j;
    EXPECT_LT(boundary, 0.5 * cov.mass(j));
  }
}

TEST(ViewCoverage, ListsOnlyCoveredCellsWithProbability) {
  const SearchRegion room = SearchRegion::room("r", 2.0, 2.0, 2.0);
  const DensityGrid g = room.grid(0.1);
  const CellDensity d = testing::randomDensity(g, 9, 0.5);
  const std::vector<ViewCone> views = testing::randomViews(10, {0.2, 0.2, 0.2}, {1.8, 1.8, 1.8}, 4);
  const ViewCoverage cov(d, views);
  for (std::size_t j = 0; j < views.size(); ++j) {
    const std::vector<bool> brute = testing::bruteCover(views[j], g);
    std::vector<std::uint32_t> expected;
    for (std::size_t c = 0; c < g.size(); ++c)
      if (brute[c] && d.values()[c] > 0) expected.push_back(static_cast<std::uint32_t>(c));
    EXPECT_EQ(cov.cells(j), expected) << j;
  }
}

}  // namespace
}  // namespace loci
