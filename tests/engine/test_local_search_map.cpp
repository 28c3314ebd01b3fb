#include "engine/approx/local_search_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

TEST(LocalSearchMap, ReachesTheExactOptimumOnSmallModels) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.3;
  int optimal = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(8, 10, 3);
    InferenceResult exact;
    try {
      exact = BruteForce().run(g);
    } catch (const InconsistentEvidence&) {
      continue;  // no feasible assignment: covered by SaysWhenNothingIsFeasible
    }
    LocalSearchMapParams p;
    p.seed = seed;
    const MapResult ls = LocalSearchMap(p).run(g);
    ASSERT_TRUE(ls.feasible) << "seed " << seed;
    EXPECT_LE(ls.logScore, exact.map->logScore + 1e-9);  // never better than the optimum
    EXPECT_NEAR(ls.logScore, g.logScore(ls.assignment), 1e-9);
    ++total;
    if (std::abs(ls.logScore - exact.map->logScore) < 1e-9) ++optimal;
  }
  // Local search is a heuristic; on these tiny models it should nearly always find the optimum.
  EXPECT_GE(total, 20);
  EXPECT_GE(optimal, total - 2) << optimal << " of " << total;
}

TEST(LocalSearchMap, RepairsAnInfeasibleStart) {
  // A chain of "not equal" hard constraints over booleans: only alternating assignments work.
  FactorGraph g;
  for (int i = 0; i < 12; ++i) g.addVariable(Variable("b" + std::to_string(i), 2));
  for (VarId i = 0; i + 1 < 12; ++i) g.addFactor(Factor({i, i + 1}, {2, 2}, {0, 1, 1, 0}));
  const MapResult r = LocalSearchMap().run(g, std::vector<std::size_t>(12, 0));
  ASSERT_TRUE(r.feasible);
  for (VarId i = 0; i + 1 < 12; ++i) EXPECT_NE(r.assignment[i], r.assignment[i + 1]);
}

TEST(LocalSearchMap, SaysWhenNothingIsFeasible) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  g.addFactor(Factor({0}, {2}, {0.0, 0.0}));
  const MapResult r = LocalSearchMap().run(g);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.logScore, -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace loci
