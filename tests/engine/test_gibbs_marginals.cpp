// Gibbs marginals against brute-force enumeration on random small models: every entry
// within a few Monte-Carlo standard errors, errors and standard errors shrinking with
// more samples, the same result at any thread count, clamps kept.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/approx/gibbs_marginals.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

struct Errors {
  double maxAbs = 0.0, meanSe = 0.0, maxZ = 0.0;
};

Errors errors(const GibbsMarginalsResult& r, const InferenceResult& exact) {
  Errors e;
  std::size_t n = 0;
  for (std::size_t v = 0; v < exact.marginals.size(); ++v)
    for (std::size_t x = 0; x < exact.marginals[v].size(); ++x) {
      const double d = std::abs(r.inference.marginals[v][x] - exact.marginals[v][x]);
      const double se = r.stdError[v][x];
      e.maxAbs = std::max(e.maxAbs, d);
      e.meanSe += se;
      e.maxZ = std::max(e.maxZ, d / (se + 1e-4));
      ++n;
    }
  e.meanSe /= double(n);
  return e;
}

class GibbsMarginalsVsExact : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(GibbsMarginalsVsExact, WithinFewStandardErrors) {
  testing::RandomModelOptions o;
  o.logScale = 0.7;
  testing::RandomModels rm(GetParam(), o);
  const FactorGraph g = GetParam() % 2 ? rm.grid(3, 3) : rm.dense(7, 10, 3);
  GibbsMarginalsParams p;
  p.samples = 8000;
  p.burnIn = 200;
  p.seed = GetParam();
  const GibbsMarginalsResult r = GibbsMarginals(p).run(g);
  const Errors e = errors(r, BruteForce().run(g));
  EXPECT_EQ(r.inference.method, "gibbs");
  EXPECT_EQ(r.samplesPerChain, 8000u);
  EXPECT_LT(e.maxZ, 5.0) << "largest error " << e.maxAbs;
  EXPECT_GT(e.meanSe, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Seeds, GibbsMarginalsVsExact, ::testing::Range<std::uint64_t>(1, 9));

TEST(GibbsMarginals, ErrorShrinksWithSamples) {
  double small = 0.0, large = 0.0, seSmall = 0.0, seLarge = 0.0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(seed + 40);
    const FactorGraph g = rm.grid(3, 3);
    const InferenceResult exact = BruteForce().run(g);
    GibbsMarginalsParams p;
    p.burnIn = 100;
    p.seed = seed;
    p.samples = 500;
    const Errors a = errors(GibbsMarginals(p).run(g), exact);
    p.samples = 32000;
    const Errors b = errors(GibbsMarginals(p).run(g), exact);
    small += a.maxAbs;
    large += b.maxAbs;
    seSmall += a.meanSe;
    seLarge += b.meanSe;
  }
  // 64 times the samples: errors ~8 times smaller; asked for 3.
  EXPECT_LT(large * 3.0, small);
  EXPECT_LT(seLarge * 3.0, seSmall);
}

TEST(GibbsMarginals, SameAtAnyThreadCount) {
  testing::RandomModels rm(5);
  const FactorGraph g = rm.grid(3, 4);
  GibbsMarginalsParams p;
  p.samples = 1000;
  p.chains = 3;
  const GibbsMarginalsResult one = GibbsMarginals(p).run(g);
  p.threads = 2;
  const GibbsMarginalsResult two = GibbsMarginals(p).run(g);
  EXPECT_EQ(one.inference.marginals, two.inference.marginals);
  EXPECT_EQ(one.stdError, two.stdError);
}

TEST(GibbsMarginals, KeepsClampsAndRefusesBadParams) {
  testing::RandomModels rm(6);
  const FactorGraph g = rm.chain(5);
  Evidence e;
  e.clamp(2, 1);
  GibbsMarginalsParams p;
  p.samples = 2000;
  const GibbsMarginalsResult r = GibbsMarginals(p).run(g, e);
  const InferenceResult exact = BruteForce().run(g, e);
  EXPECT_EQ(r.inference.marginals[2][1], 1.0);
  EXPECT_EQ(r.stdError[2][1], 0.0);
  EXPECT_LT(errors(r, exact).maxZ, 5.0);
  p.batches = 0;
  EXPECT_THROW(GibbsMarginals{p}, InvalidArgument);
  p = {};
  p.chains = 1;
  p.batches = 1;
  EXPECT_THROW(GibbsMarginals{p}, InvalidArgument);
}

}  // namespace
}  // namespace loci
