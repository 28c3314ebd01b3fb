// The random environments and priors of the simulation (sec. VI-A), and the simulation's
// rows against plans made here.
#include <gtest/gtest.h>

#include <cmath>

#include "search/planner.h"
#include "search/random_problem.h"
#include "search/simulation.h"

namespace loci::search {
namespace {

TEST(RandomProblem, EnvironmentsFollowTheDocumentedShape) {
  for (std::size_t rooms : {1, 4, 10}) {
    const RandomProblem env({rooms, 7});
    const Problem p = env.draw(0);
    ASSERT_EQ(p.numRooms(), rooms);
    EXPECT_EQ(p.placeName(p.startPlace()), "corridor");
    for (std::size_t r = 0; r < rooms; ++r) {
      const std::size_t landmarks = p.configurationsIn(r).size() - 2;  // IN room, the box, one per landmark
      EXPECT_GE(landmarks, 1u);
      EXPECT_LE(landmarks, 3u);
      EXPECT_EQ(p.actionsIn(r).size(), 1 + 2 * landmarks + 2);
      std::size_t special = 0;
      for (std::size_t a : p.actionsIn(r)) {
        const Action& x = p.action(a);
        EXPECT_GT(x.costFailure, 0.0);
        EXPECT_GE(x.costSuccess, 0.4 * x.costFailure - 1e-9);
        EXPECT_LE(x.costSuccess, 0.6 * x.costFailure + 1e-9);
        for (const CostAfterFailure& f : x.afterFailed) {
          ++special;
          EXPECT_LT(f.costFailure, x.costFailure);
        }
      }
      EXPECT_EQ(special, 1u);
      EXPECT_TRUE(std::isfinite(p.travelCost(p.startPlace(), r)));
    }
    EXPECT_GT(p.futureCost(), 0.0);
  }
}

TEST(RandomProblem, PriorsAreReproducibleAndRoundTrip) {
  const RandomProblem env({4, 3});
  const Problem a = env.draw(5), b = env.draw(5), c = env.draw(6);
  EXPECT_TRUE(a.equals(b, 0.0));
  EXPECT_FALSE(a.equals(c, 1e-6));
  EXPECT_GE(a.absent(), 0.1);
  EXPECT_LE(a.absent(), 0.3);
  const Problem back = Problem::fromJsonText(a.toJson().dump());
  EXPECT_TRUE(back.equals(a, 0.0));
  // Another seed, another environment.
  EXPECT_FALSE(RandomProblem({4, 4}).draw(5).equals(a, 1e-6));
}

TEST(Simulation, RowsAreThePlansOfEachPrior) {
  SimulationParams p;
  p.rooms = 2;
  p.distributions = 4;
  p.maxDepth = 3;
  p.exhaustiveMaxDepth = 2;
  p.seed = 9;
  std::size_t calls = 0, last = 0;
  p.progress = [&](std::size_t done, std::size_t total) {
    ++calls;
    EXPECT_EQ(done, calls);
    last = total;
  };
  const SimulationResult r = Simulation::run(p);
  ASSERT_EQ(r.rows.size(), 3u * 3 + 2);  // exhaustive only to depth 2
  EXPECT_EQ(calls, last);
  EXPECT_EQ(calls, 4u * r.rows.size());
  EXPECT_EQ(r.find(Policy::Exhaustive, 3), nullptr);
  const RandomProblem env({2, 9, p.stopThreshold});
  for (const SimulationRow& row : r.rows) {
    ASSERT_EQ(row.costs.size(), 4u);
    double mean = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const Plan plan = Planner({row.policy, row.depth}).plan(env.draw(k));
      EXPECT_DOUBLE_EQ(row.costs[k], plan.cost.expectedCost);
      mean += plan.cost.expectedCost / 4;
    }
    EXPECT_NEAR(row.mean, mean, 1e-9 * mean);
    double ss = 0;
    for (double c : row.costs) ss += (c - row.mean) * (c - row.mean);
    EXPECT_NEAR(row.stddev, std::sqrt(ss / 3), 1e-9 * mean);
    EXPECT_GT(row.meanActions, 0.0);
    EXPECT_GE(row.msPerAction, 0.0);
  }
}

}  // namespace
}  // namespace loci::search
