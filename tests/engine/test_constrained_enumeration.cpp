#include "engine/exact/constrained_enumeration.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// Marginals, log Z and MAP score against enumeration of every joint state.
void expectMatchesBruteForce(const FactorGraph& g, const Evidence& e, bool forwardChecking, std::uint64_t seed) {
  InferenceResult exact;
  try {
    exact = BruteForce().run(g, e);
  } catch (const InconsistentEvidence&) {
    ConstrainedEnumerationParams p;
    p.forwardChecking = forwardChecking;
    EXPECT_THROW(ConstrainedEnumeration(p).run(g, e), InconsistentEvidence) << "seed " << seed;
    return;
  }
  ConstrainedEnumerationParams p;
  p.forwardChecking = forwardChecking;
  ConstrainedEnumeration::Stats stats;
  const InferenceResult r = ConstrainedEnumeration(p).run(g, e, &stats);
  SCOPED_TRACE("seed " + std::to_string(seed));
  ASSERT_TRUE(r.logZ.has_value());
  EXPECT_NEAR(*r.logZ, *exact.logZ, 1e-9);
  EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 1e-9);
  ASSERT_TRUE(r.map.has_value());
  EXPECT_TRUE(r.map->feasible);
  EXPECT_TRUE(r.map->exact);
  EXPECT_NEAR(r.map->logScore, exact.map->logScore, 1e-9);
  const FactorGraph conditioned = e.empty() ? g : condition(g, e);
  EXPECT_NEAR(conditioned.logScore(r.map->assignment), r.map->logScore, 1e-9);
  EXPECT_NEAR(*r.map->logProbability, *exact.map->logProbability, 1e-9);
  // Every full assignment visited is a solution; the count of nonzero states is a
  // property of the model, checked against a direct count.
  double nonzero = 0;
  std::vector<std::size_t> x(g.numVariables(), 0);
  const auto cards = g.cards();
  for (;;) {
    if (conditioned.logScore(x) > -std::numeric_limits<double>::infinity()) nonzero += 1;
    std::size_t v = 0;
    for (; v < x.size(); ++v) {
      if (++x[v] < cards[v]) break;
      x[v] = 0;
    }
    if (v == x.size()) break;
  }
  EXPECT_EQ(stats.solutions, nonzero);
}

TEST(ConstrainedEnumeration, MatchesBruteForceOnDenseModelsWithManyHardZeros) {
  for (double zeros : {0.3, 0.6, 0.8}) {
    testing::RandomModelOptions o;
    o.zeroProbability = zeros;
    o.maxCard = 3;
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      testing::RandomModels rm(seed, o);
      const FactorGraph g = rm.dense(9, 14, 4);
      expectMatchesBruteForce(g, {}, true, seed);
      expectMatchesBruteForce(g, {}, false, seed);
    }
  }
}

TEST(ConstrainedEnumeration, MatchesBruteForceOnGridsWithEvidence) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.4;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.grid(3, 4);
    Evidence e;
    e.clamp(static_cast<VarId>(rm.uniform(0, 11)), 0);
    Evidence soft;
    const VarId v = static_cast<VarId>(rm.uniform(0, 11));
    std::vector<double> w(g.variable(v).card(), 1.0);
    w[0] = 0.0;  // a hard zero from the evidence
    soft.likelihood(v, w);
    expectMatchesBruteForce(g, e, true, seed);
    expectMatchesBruteForce(g, soft, true, seed);
  }
}

TEST(ConstrainedEnumeration, HandlesLogSpaceFactorsAndConstants) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.5;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph lin = rm.dense(7, 10, 3);
    FactorGraph logg;
    for (const Variable& v : lin.variables()) logg.addVariable(v);
    for (const Factor& f : lin.factors()) logg.addFactor(f.toLog());
    logg.addFactor(Factor::scalar(2.5));  // a constant multiplies Z only
    InferenceResult a, b;
    try {
      a = BruteForce().run(lin);
    } catch (const InconsistentEvidence&) {
      continue;
    }
    b = ConstrainedEnumeration().run(logg);
    EXPECT_NEAR(*b.logZ, *a.logZ + std::log(2.5), 1e-9);
    EXPECT_LT(maxMarginalDiff(a.marginals, b.marginals), 1e-9);
    EXPECT_NEAR(b.map->logScore, a.map->logScore + std::log(2.5), 1e-9);
  }
}

TEST(ConstrainedEnumeration, PrunesOnAHardConstraintChain) {
  // "Not equal" between neighbours of 20 booleans: exactly 2 solutions out of 2^20; the
  // search must visit only a few nodes per solution.
  FactorGraph g;
  for (int i = 0; i < 20; ++i) g.addVariable(Variable("b" + std::to_string(i), 2));
  for (VarId i = 0; i + 1 < 20; ++i) g.addFactor(Factor({i, i + 1}, {2, 2}, {0, 1, 1, 0}));
  g.addFactor(Factor({0}, {2}, {1.0, 3.0}));
  ConstrainedEnumeration::Stats stats;
  const InferenceResult r = ConstrainedEnumeration().run(g, {}, &stats);
  EXPECT_EQ(stats.solutions, 2);
  EXPECT_LE(stats.nodes, 2 * 20);
  EXPECT_NEAR(*r.logZ, std::log(4.0), 1e-12);
  EXPECT_NEAR(r.marginals[0][1], 0.75, 1e-12);
  EXPECT_NEAR(r.marginals[1][0], 0.75, 1e-12);
  EXPECT_EQ(r.map->assignment[0], 1u);
  EXPECT_EQ(r.map->assignment[1], 0u);
}

TEST(ConstrainedEnumeration, SaysWhenNothingIsFeasibleAndWhenTooLarge) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  g.addVariable(Variable("b", 2));
  g.addFactor(Factor({0, 1}, {2, 2}, {0, 1, 1, 0}));
  g.addFactor(Factor({0, 1}, {2, 2}, {1, 0, 0, 1}));
  EXPECT_THROW(ConstrainedEnumeration().run(g), InconsistentEvidence);

  FactorGraph free;
  for (int i = 0; i < 16; ++i) free.addVariable(Variable("v" + std::to_string(i), 2));
  ConstrainedEnumerationParams p;
  p.maxNodes = 1000;
  EXPECT_THROW(ConstrainedEnumeration(p).run(free), ModelTooLarge);
}

TEST(ConstrainedEnumeration, OrderIsAPermutation) {
  testing::RandomModels rm(7, {});
  const FactorGraph g = rm.dense(12, 20, 3);
  auto ord = ConstrainedEnumeration::order(g);
  std::sort(ord.begin(), ord.end());
  for (VarId v = 0; v < 12; ++v) EXPECT_EQ(ord[v], v);
}

}  // namespace
}  // namespace loci
