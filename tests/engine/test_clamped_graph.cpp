#include "engine/graph/clamped_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// Random clamps on seeded random models, linear and log space: the reduced graph's
// marginals (expanded) and log Z + logConstant equal brute force on condition(g, e),
// and every reduced assignment scores, expanded, as in the original graph.
TEST(ClampedGraph, EqualsConditioningOnRandomModels) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    testing::RandomModelOptions o;
    o.zeroProbability = seed % 3 == 0 ? 0.2 : 0.0;
    testing::RandomModels rm(seed, o);
    FactorGraph g = rm.dense(7, 9, 3);
    if (seed % 2 == 0) {  // the same model in log space
      FactorGraph lg;
      for (const Variable& v : g.variables()) lg.addVariable(v);
      for (const Factor& f : g.factors()) lg.addFactor(f.toLog());
      g = lg;
    }
    Evidence e;
    for (VarId v = 0; v < g.numVariables(); ++v)
      if (rm.uniform(0, 2) == 0) e.clamp(v, rm.uniform(0, g.variable(v).card() - 1));
    InferenceResult bf;
    try {
      bf = BruteForce().run(condition(g, e));
    } catch (const InconsistentEvidence&) {
      const ClampedGraph c(g, e);
      if (c.graph().numVariables() == 0) {
        EXPECT_EQ(c.logConstant(), -std::numeric_limits<double>::infinity());
      }
      continue;
    }
    const ClampedGraph c(g, e);
    ASSERT_EQ(c.graph().numVariables() + e.hard().size(), g.numVariables());
    for (std::size_t i = 0; i < c.graph().numVariables(); ++i) {
      EXPECT_EQ(c.reducedId(c.original()[i]), static_cast<VarId>(i));
      EXPECT_EQ(c.graph().variable(static_cast<VarId>(i)).name(), g.variable(c.original()[i]).name());
    }
    double logZ = c.logConstant();
    std::vector<std::vector<double>> marginals;
    if (c.graph().numVariables() > 0) {
      const InferenceResult r = BruteForce().run(c.graph());
      logZ += *r.logZ;
      marginals = r.marginals;
    }
    EXPECT_NEAR(logZ, *bf.logZ, 1e-9) << "seed " << seed;
    EXPECT_LT(maxMarginalDiff(c.expandMarginals(marginals), bf.marginals), 1e-9) << "seed " << seed;
    // Scores: reduced + constant = original, at a few assignments of the free variables.
    for (int k = 0; k < 5; ++k) {
      std::vector<std::size_t> x(c.graph().numVariables());
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = rm.uniform(0, c.graph().variable(static_cast<VarId>(i)).card() - 1);
      const auto full = c.expand(x);
      EXPECT_EQ(c.restrict(full), x);
      for (auto [v, s] : e.hard()) EXPECT_EQ(full[v], s);
      const double a = c.graph().logScore(x) + c.logConstant(), b = g.logScore(full);
      if (std::isinf(b)) {
        EXPECT_EQ(a, b);
      } else {
        EXPECT_NEAR(a, b, 1e-9);
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(ClampedGraph, RefusesSoftEvidence) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  Evidence e;
  e.likelihood(0, {0.5, 1.0});
  EXPECT_THROW(ClampedGraph(g, e), InvalidArgument);
}

}  // namespace
}  // namespace loci
