// The chain-graph sampler's empirical marginals against the junction tree's on the
// learning fixture's model (an undirected component over x, components {y, z} with a
// normaliser given x, poisson children), drawn forward/exactly and by Gibbs.
#include <gtest/gtest.h>

#include <random>

#include "engine/inference.h"
#include "learn/model_sampler.h"
#include "tests/learn/learn_fixtures.h"

namespace loci::testing {
namespace {

std::vector<std::vector<double>> empirical(learn::ModelSampler& s, const FactorGraph& g, std::size_t n) {
  std::vector<std::vector<double>> m(g.numVariables());
  for (VarId v = 0; v < g.numVariables(); ++v) m[v].assign(g.variable(v).card(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto x = s.draw();
    for (VarId v = 0; v < x.size(); ++v) m[v][x[v]] += 1.0 / static_cast<double>(n);
  }
  return m;
}

TEST(ModelSampler, MarginalsMatchTheJunctionTree) {
  std::mt19937_64 rng(21);
  const dsl::Model model = learnModel();
  const dsl::ParameterSet ps = learnParameters(rng);
  const dsl::GroundModel g = dsl::Grounder().ground(model, learnInstances(4, true), &ps);
  const InferenceResult exact = infer(g.graph, {}, InferOptions{});
  for (const bool gibbs : {false, true}) {
    learn::ModelSamplerParams p;
    p.seed = 21;
    p.gibbs.thinning = 3;
    if (gibbs) p.exactStates = 1;  // every component that is not a single cpt/poisson by Gibbs
    learn::ModelSampler s(g, p);
    EXPECT_GT(s.forwardComponents(), 0u);
    EXPECT_EQ(s.gibbsComponents() > 0, gibbs);
    // 20000 draws: standard errors under 0.0035 per marginal entry.
    EXPECT_LT(maxMarginalDiff(empirical(s, g.graph, 20000), exact.marginals), gibbs ? 0.03 : 0.02)
        << (gibbs ? "gibbs" : "exact");
  }
}

}  // namespace
}  // namespace loci::testing
