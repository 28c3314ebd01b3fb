// Tours of a step's views (nearest neighbour, floor-plane distance) and candidate views
// in reachable space.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "search/search_region.h"
#include "search/view_sampler.h"
#include "search/view_tour.h"
#include "search_fixtures.h"

namespace loci {
namespace {

TEST(ViewTour, NearestNeighbourOrderAndItsCost) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const std::vector<ViewCone> views = testing::randomViews(12, {0, 0, 1.4}, {5, 4, 1.4}, seed);
    const Eigen::Vector2d start(0.5, 0.5);
    ViewTourParams p;
    p.perViewCost = 0.7;
    const ViewTour t = ViewTour::plan(start, views, p);
    ASSERT_EQ(t.order().size(), views.size());
    // Independently: from where the robot is, the closest unvisited view next.
    Eigen::Vector2d at = start;
    std::vector<bool> seen(views.size(), false);
    double travel = 0;
    for (std::size_t m = 0; m < views.size(); ++m) {
      std::size_t next = 0;
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t v = 0; v < views.size(); ++v) {
        const double d = std::hypot(views[v].position.x() - at.x(), views[v].position.y() - at.y());
        if (!seen[v] && d < best) {
          best = d;
          next = v;
        }
      }
      EXPECT_EQ(t.order()[m], next);
      EXPECT_NEAR(t.legs()[m], best, 1e-12);
      travel += best;
      EXPECT_NEAR(t.prefixCosts()[m], travel + 0.7 * static_cast<double>(m + 1), 1e-12);
      seen[next] = true;
      at = views[next].position.head<2>();
    }
    EXPECT_NEAR(t.travel(), travel, 1e-12);
    EXPECT_NEAR(t.cost(), travel + 0.7 * 12, 1e-12);
    EXPECT_EQ(t.end(), at);
  }
  const ViewTour empty = ViewTour::plan({1, 2}, {});
  EXPECT_EQ(empty.cost(), 0.0);
  EXPECT_EQ(empty.end(), Eigen::Vector2d(1, 2));
  ViewTourParams bad;
  bad.perViewCost = -1;
  EXPECT_THROW(ViewTour::plan({0, 0}, {}, bad), InvalidArgument);
}

TEST(ViewSampler, CandidatesStandOnTheReachableFloorAtCameraHeight) {
  const SearchObstacle table{"table", {1.0, 1.0, 0.0}, {2.0, 1.6, 0.75}, false};
  const SearchObstacle shelf{"shelf", {3.5, 0.0, 0.0}, {4.0, 3.0, 2.0}, true};
  const SearchRegion room = SearchRegion::room("r", 4.0, 3.0, 2.5, {table, shelf});
  ViewSamplerParams p;
  p.count = 300;
  p.seed = 42;
  const std::vector<ViewCone> views = ViewSampler(p).sample(room);
  ASSERT_EQ(views.size(), 300u);
  double minPan = 10, maxPan = -10;
  for (const auto& v : views) {
    const Eigen::Vector2d xy = v.position.head<2>();
    EXPECT_TRUE(room.reachable(xy, p.robotRadius));
    EXPECT_GE(table.footprintDistance(xy), 0.3 - 1e-12);
    EXPECT_LE(xy.x(), 3.5 - 0.3 + 1e-12);  // the shelf's footprint blocks even though it is hollow
    EXPECT_NEAR(v.position.z(), 1.4, 1e-12);
    EXPECT_GE(v.tilt, p.tiltMin);
    EXPECT_LE(v.tilt, p.tiltMax);
    minPan = std::min(minPan, v.pan);
    maxPan = std::max(maxPan, v.pan);
    EXPECT_EQ(v.maxRange, p.camera.maxRange);
  }
  EXPECT_LT(minPan, 0.3);
  EXPECT_GT(maxPan, 2 * M_PI - 0.3);
  // Seeded: the same seed gives the same candidates, another seed others.
  const std::vector<ViewCone> again = ViewSampler(p).sample(room);
  for (std::size_t i = 0; i < views.size(); ++i) EXPECT_TRUE(views[i].equals(again[i], 0.0));
  p.seed = 43;
  EXPECT_FALSE(ViewSampler(p).sample(room)[0].equals(views[0]));

  const SearchObstacle block{"block", {0, 0, 0}, {4, 3, 1}, false};
  const SearchRegion blocked = SearchRegion::room("b", 4.0, 3.0, 2.5, {block});
  p.attemptsPerView = 100;
  EXPECT_THROW(ViewSampler(p).sample(blocked), InvalidArgument);
  p.tiltMin = 1;
  p.tiltMax = 0;
  EXPECT_THROW((void)ViewSampler(p), InvalidArgument);
}

}  // namespace
}  // namespace loci
