#include "engine/exact/brute_force.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// The joint as one big factor, built with Factor products: an independent path.
Factor joint(const FactorGraph& g) {
  Factor j;
  for (const Factor& f : g.factors()) j *= f;
  return j;
}

TEST(BruteForce, AgreesWithTheJointTable) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.2;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(6, 7, 3);
    const Factor j = joint(g);
    const InferenceResult r = BruteForce().run(g);
    ASSERT_TRUE(r.logZ.has_value());
    EXPECT_NEAR(*r.logZ, std::log(j.total()), 1e-10) << "seed " << seed;
    for (VarId v = 0; v < g.numVariables(); ++v) {
      const Factor m = j.sumMarginal({v}).normalized();
      for (std::size_t s = 0; s < m.size(); ++s) EXPECT_NEAR(r.marginals[v][s], m[s], 1e-12);
    }
    // The MAP is the largest joint entry.
    ASSERT_TRUE(r.map.has_value());
    EXPECT_NEAR(r.map->logScore, std::log(j.maxValue()), 1e-10);
    EXPECT_NEAR(*r.map->logProbability, std::log(j.maxValue() / j.total()), 1e-10);
  }
}

TEST(BruteForce, EvidenceConditions) {
  testing::RandomModels rm(7);
  const FactorGraph g = rm.chain(5);
  Evidence e;
  e.clamp(2, 1);
  e.likelihood(4, std::vector<double>(g.variable(4).card(), 0.5));
  const InferenceResult r = BruteForce().run(g, e);
  EXPECT_DOUBLE_EQ(r.marginals[2][1], 1.0);
  // Z given evidence is the joint summed over x2 = 1, times 0.5 for the flat likelihood.
  const Factor j = joint(g).reduce(2, 1);
  EXPECT_NEAR(*r.logZ, std::log(j.total() * 0.5), 1e-10);
}

TEST(BruteForce, InconsistentEvidenceIsNamed) {
  FactorGraph g;
  g.addVariable(Variable("door", {"open", "closed"}));
  g.addFactor(Factor({0}, {2}, {1.0, 0.0}));
  Evidence e;
  e.clamp(0, 1);
  try {
    BruteForce().run(g, e);
    FAIL() << "expected InconsistentEvidence";
  } catch (const InconsistentEvidence& ex) {
    EXPECT_NE(std::string(ex.what()).find("door=closed"), std::string::npos) << ex.what();
  }
}

}  // namespace
}  // namespace loci
