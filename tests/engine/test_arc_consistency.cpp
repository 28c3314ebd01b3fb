#include "engine/arc_consistency.h"

#include <gtest/gtest.h>

#include "engine/brute_force.h"
#include "engine/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// Soundness against enumeration: every state with positive marginal stays in its
// domain, so a feasible model never loses a domain; conditioning on the forced
// states leaves the marginals unchanged.
TEST(ArcConsistency, KeepsEveryStateOfASolutionAndForcesOnlyTrueStates) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.6;
  int forcedSome = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(8, 12, 3);
    const auto d = ArcConsistency::run(g);
    InferenceResult bf;
    try {
      bf = BruteForce().run(g);
    } catch (const InconsistentEvidence&) {
      continue;  // Z = 0: arc consistency may or may not notice (it is not complete)
    }
    ASSERT_TRUE(d.has_value()) << "seed " << seed << ": a feasible model lost a domain";
    for (VarId v = 0; v < g.numVariables(); ++v)
      for (std::size_t s = 0; s < g.variable(v).card(); ++s)
        if (bf.marginals[v][s] > 0.0) {
          EXPECT_TRUE((*d)[v][s]) << "seed " << seed;
        }
    const auto e = ArcConsistency::forcedStates(g);
    ASSERT_TRUE(e.has_value());
    if (!e->empty()) ++forcedSome;
    const InferenceResult c = BruteForce().run(condition(g, *e));
    EXPECT_LT(maxMarginalDiff(c.marginals, bf.marginals), 1e-9) << "seed " << seed;
    EXPECT_NEAR(*c.logZ, *bf.logZ, 1e-9);
  }
  EXPECT_GT(forcedSome, 0);
}

TEST(ArcConsistency, PropagatesAlongAChain) {
  // x0 = 1 and "equal" links: every variable is forced to 1.
  FactorGraph g;
  for (int i = 0; i < 6; ++i) g.addVariable(Variable("b" + std::to_string(i), 2));
  g.addFactor(Factor({0}, {2}, {0.0, 1.0}));
  for (VarId i = 0; i + 1 < 6; ++i) g.addFactor(Factor({i, i + 1}, {2, 2}, {1, 0, 0, 1}));
  const auto e = ArcConsistency::forcedStates(g);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->hard().size(), 6u);
  for (const auto& [v, s] : e->hard()) EXPECT_EQ(s, 1u) << v;
  g.addFactor(Factor({5}, {2}, {1.0, 0.0}));  // now contradictory
  EXPECT_FALSE(ArcConsistency::run(g).has_value());
}

}  // namespace
}  // namespace loci
