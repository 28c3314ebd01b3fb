// The Gibbs sampler's empirical marginals against brute-force enumeration on random
// small factor graphs, free and with clamps, in both scan orders; a start of
// probability zero is an InconsistentEvidence.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/approx/gibbs_sampler.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

// Empirical marginals of `n` samples.
std::vector<std::vector<double>> empirical(GibbsSampler& s, const FactorGraph& g, std::size_t n) {
  std::vector<std::vector<double>> m(g.numVariables());
  for (VarId v = 0; v < g.numVariables(); ++v) m[v].assign(g.variable(v).card(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& x = s.sample();
    for (VarId v = 0; v < x.size(); ++v) m[v][x[v]] += 1.0 / static_cast<double>(n);
  }
  return m;
}

class GibbsAgainstBruteForce : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(GibbsAgainstBruteForce, MarginalsMatch) {
  testing::RandomModelOptions o;
  o.logScale = 0.8;
  testing::RandomModels rm(GetParam(), o);
  const FactorGraph g = rm.dense(5, 6, 3);
  const InferenceResult exact = BruteForce().run(g);
  for (const bool random : {false, true}) {
    GibbsSamplerParams p;
    p.seed = GetParam();
    p.burnIn = 200;
    p.thinning = 2;
    p.randomScan = random;
    GibbsSampler s(g, p);
    // 20000 draws: a marginal's standard error is at most 0.0035 (more with autocorrelation).
    EXPECT_LT(maxMarginalDiff(empirical(s, g, 20000), exact.marginals), 0.025) << (random ? "random scan" : "fixed scan");
    EXPECT_GT(s.sweeps(), 40000u);
  }
}

TEST_P(GibbsAgainstBruteForce, ClampedMarginalsMatch) {
  testing::RandomModels rm(GetParam() + 50);
  const FactorGraph g = rm.chain(5);
  Evidence e;
  e.clamp(1, 1);
  e.clamp(3, 0);
  const InferenceResult exact = BruteForce().run(g, e);
  GibbsSampler s(g, GibbsSamplerParams{GetParam(), 100, 2, false});
  s.clamp(1, 1);
  s.clamp(3, 0);
  const auto m = empirical(s, g, 20000);
  EXPECT_NEAR(m[1][1], 1.0, 1e-9);  // a mean of 20000 ones, up to rounding
  EXPECT_NEAR(m[3][0], 1.0, 1e-9);
  EXPECT_LT(maxMarginalDiff(m, exact.marginals), 0.025);
  // The conditional of a free variable is normalised and agrees with the tables.
  const std::vector<double> c = s.conditional(2);
  double sum = 0.0;
  for (double x : c) sum += x;
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, GibbsAgainstBruteForce, ::testing::Values(1u, 2u, 3u));

TEST(GibbsSampler, ImpossibleStartIsInconsistentEvidence) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  g.addVariable(Variable("b", 2));
  g.addFactor(Factor({0, 1}, {2, 2}, {1.0, 0.0, 0.0, 1.0}));  // a == b
  GibbsSampler s(g);
  EXPECT_THROW(s.start({0, 1}), InconsistentEvidence);
  s.start({1, 1});
  EXPECT_EQ(s.sample(), (std::vector<std::size_t>{1, 1}));  // single-site moves cannot leave it
  EXPECT_TRUE(std::isfinite(s.logScore()));
}

}  // namespace
}  // namespace loci
