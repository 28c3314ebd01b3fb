// The inverse use of the models: densities over trajector positions.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "engine/base/error.h"
#include "perception/relation_density.h"
#include "scene_fixtures.h"

namespace loci {
namespace {

using testing::boxAt;

TEST(RelationDensity, OnTablePeaksAtRestingHeightOverTheTable) {
  const WorldShape table = boxAt({1.0, 0.6, 0.05}, {0, 0, 0.7});  // top at 0.725
  const GeometrySpec cube = GeometrySpec::box({0.1, 0.1, 0.1});
  DensityGrid grid;
  grid.lower = {-0.8, -0.5, 0.6};
  grid.upper = {0.8, 0.5, 1.0};
  grid.resolution = {8, 5, 40};  // z cells 1 cm: centres at 0.605 ... 0.995
  const RelationDensity d = relationDensity(SpatialRelation::On, cube, Eigen::Quaterniond::Identity(), table, grid);
  const double sum = std::accumulate(d.values().begin(), d.values().end(), 0.0);
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const Eigen::Vector3d peak = grid.cellCentre(d.argmax());
  EXPECT_NEAR(peak.z(), 0.775, 0.006);  // cube centre when resting on the top
  EXPECT_LE(std::abs(peak.x()), 0.5 + 1e-9);
  EXPECT_LE(std::abs(peak.y()), 0.3 + 1e-9);
  // Every resting position well inside the top is as good as the peak (ON = 1 there);
  // off the table at the same height the density all but vanishes.
  const double top = d.values()[d.argmax()];
  EXPECT_NEAR(d.at(3, 2, 17), top, 1e-9 * top);  // (-0.1, 0, 0.775)
  EXPECT_LT(d.at(0, 2, 17), 1e-6 * top);         // (-0.7, 0, 0.775)
  EXPECT_LT(d.at(3, 2, 30), 1e-6 * top);         // 13 cm above the top

  // Against the forward model, computed directly (no cached Minkowski difference): the
  // density is proportional to it.
  const OnModel on;
  const std::size_t ref = d.argmax();
  const double fRef = on.value(WorldShape::place(cube, testing::poseAt(grid.cellCentre(ref))), table);
  EXPECT_GT(fRef, 0.5);
  for (std::size_t c = 0; c < grid.size(); c += 37) {
    const double f = on.value(WorldShape::place(cube, testing::poseAt(grid.cellCentre(c))), table);
    EXPECT_NEAR(d.values()[c] / d.values()[ref], f / fRef, 1e-9) << c;
  }
}

TEST(RelationDensity, InBowlPeaksInsideTheBowl) {
  const WorldShape bowl = WorldShape::place(testing::bowlGeometry(), testing::poseAt({0.3, 0.2, 0.0}));
  const GeometrySpec ball = testing::ballGeometry(0.03, 6, 8);
  DensityGrid grid;
  grid.lower = {0.0, -0.1, 0.0};
  grid.upper = {0.6, 0.5, 0.3};
  grid.resolution = {12, 12, 6};
  const RelationDensity d = relationDensity(SpatialRelation::In, ball, Eigen::Quaterniond::Identity(), bowl, grid);
  const Eigen::Vector3d peak = grid.cellCentre(d.argmax());
  EXPECT_LT((peak.head<2>() - Eigen::Vector2d(0.3, 0.2)).norm(), 0.06);
  EXPECT_LT(peak.z(), 0.12);
  // Far from the bowl the density vanishes.
  EXPECT_EQ(d.at(0, 0, 5), 0.0);
}

TEST(RelationDensity, RejectsBadRequests) {
  const WorldShape table = boxAt({1.0, 0.6, 0.05}, {0, 0, 0.7});
  const GeometrySpec cube = GeometrySpec::box({0.1, 0.1, 0.1});
  DensityGrid grid;
  EXPECT_THROW(relationDensity(SpatialRelation::OnT, cube, Eigen::Quaterniond::Identity(), table, grid), InvalidArgument);
  DensityGrid far;
  far.lower = {10, 10, 10};
  far.upper = {11, 11, 11};
  far.resolution = {2, 2, 2};
  EXPECT_THROW(relationDensity(SpatialRelation::In, cube, Eigen::Quaterniond::Identity(), table, far), ZeroMass);
  DensityGrid inverted;
  inverted.lower = {1, 0, 0};
  inverted.upper = {0, 1, 1};
  EXPECT_THROW(relationDensity(SpatialRelation::On, cube, Eigen::Quaterniond::Identity(), table, inverted), InvalidArgument);
}

// The averaged distance terms against a fine midpoint rule of the point terms.
TEST(RelationDensity, AveragedDistanceTermsMatchNumericalIntegration) {
  const OnModel on;
  const InModel in;
  for (const auto& [lo, hi] : {std::pair{-0.05, 0.05}, {0.01, 0.06}, {-0.08, -0.02}, {-0.003, 0.2}, {0.0, 0.0}}) {
    const int n = 200000;
    double d = 0, p = 0;
    for (int i = 0; i < n; ++i) {
      const double x = lo + (hi - lo) * (i + 0.5) / n;
      d += on.distanceTerm(x);
      p += in.penetrationTerm(x);
    }
    EXPECT_NEAR(on.averagedDistanceTerm(lo, hi), d / n, 1e-6) << lo << " " << hi;
    EXPECT_NEAR(in.averagedPenetrationTerm(lo, hi), p / n, 1e-6) << lo << " " << hi;
  }
  EXPECT_THROW(on.averagedDistanceTerm(0.1, 0.0), InvalidArgument);
  EXPECT_THROW(in.averagedPenetrationTerm(0.1, 0.0), InvalidArgument);
}

// Cell averaging on a coarse grid gives each cell about the mass a fine grid gives it
// (the fine grid's cells summed), where centre samples on the coarse grid do not.
TEST(RelationDensity, CellAverageOnACoarseGridFollowsAFineGrid) {
  const WorldShape table = boxAt({1.0, 0.6, 0.05}, {0, 0, 0.7});  // top at 0.725
  const GeometrySpec cube = GeometrySpec::box({0.1, 0.1, 0.1});    // rests at 0.775
  DensityGrid coarse;
  coarse.lower = {-0.6, -0.4, 0.6};
  coarse.upper = {0.6, 0.4, 1.0};
  coarse.resolution = {6, 4, 4};  // 10 cm in z: the resting height is 2.5 cm from a centre
  DensityGrid fine = coarse;
  fine.resolution = {6, 4, 80};  // 5 mm in z
  const auto q = Eigen::Quaterniond::Identity();
  const RelationDensity f = relationDensity(SpatialRelation::On, cube, q, table, fine);
  const RelationDensity a = relationDensity(SpatialRelation::On, cube, q, table, coarse, {}, DensitySampling::CellAverage);
  const RelationDensity c = relationDensity(SpatialRelation::On, cube, q, table, coarse);
  std::vector<double> summed(coarse.size(), 0.0);
  for (std::size_t k = 0; k < 80; ++k)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t i = 0; i < 6; ++i) summed[coarse.index(i, j, k / 20)] += f.at(i, j, k);
  double tvAverage = 0, tvCentre = 0, layer = 0;
  for (std::size_t x = 0; x < coarse.size(); ++x) {
    tvAverage += std::abs(a.values()[x] - summed[x]);
    tvCentre += std::abs(c.values()[x] - summed[x]);
  }
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t i = 0; i < 6; ++i) layer += summed[coarse.index(i, j, 1)];
  // The cube rests in the layer [0.7, 0.8), where the fine grid puts nearly everything;
  // averaging follows the fine grid cell by cell far more closely than centre samples.
  EXPECT_GT(layer, 0.99);
  EXPECT_LT(tvAverage, 1e-3);
  EXPECT_GT(tvCentre, 10 * tvAverage);
}

}  // namespace
}  // namespace loci
