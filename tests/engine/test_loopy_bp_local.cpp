// Local warm starts of residual BP (engine/approx/loopy_bp.h): after setFactor on unary
// factors a run reuses the kept residuals and beliefs; it must reach the fixed point a
// cold run reaches (within the tolerance), log Z included, on loopy graphs with binary
// (fast path) and ternary (generic path) variables, and touch fewer messages; the
// domains behind InferenceResult::underflow follow the zeros.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/approx/loopy_bp.h"

namespace loci {
namespace {

// An n x n grid of weakly coupled variables with random unaries: factor i < n*n is the
// unary of variable i.
FactorGraph grid(std::size_t n, std::size_t card, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.2, 1.0), w(0.5, 1.5);
  FactorGraph g;
  for (std::size_t i = 0; i < n * n; ++i) g.addVariable(Variable("x" + std::to_string(i), card));
  for (std::size_t i = 0; i < n * n; ++i) {
    std::vector<double> t(card);
    for (double& x : t) x = u(rng);
    g.addFactor(Factor({static_cast<VarId>(i)}, {card}, t));
  }
  auto pair = [&](std::size_t a, std::size_t b) {
    std::vector<double> t(card * card);
    for (double& x : t) x = w(rng);
    g.addFactor(Factor({static_cast<VarId>(a), static_cast<VarId>(b)}, {card, card}, t));
  };
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) {
      if (c + 1 < n) pair(r * n + c, r * n + c + 1);
      if (r + 1 < n) pair(r * n + c, (r + 1) * n + c);
    }
  return g;
}

TEST(LoopyBPLocalWarmStart, EqualsAColdRunAfterEveryUnaryChange) {
  for (std::size_t card : {2u, 3u}) {
    for (bool factorBeliefs : {false, true}) {
      std::mt19937_64 rng(17 + card);
      const std::size_t n = 8;
      LoopyBPParams p;
      p.schedule = BPSchedule::Residual;
      p.tolerance = 1e-12;
      p.factorBeliefs = factorBeliefs;
      LoopyBP bp(grid(n, card, rng), p);
      bp.run();
      std::uniform_real_distribution<double> u(0.05, 1.0);
      std::size_t localUpdates = 0, coldUpdates = 0;
      for (int step = 0; step < 25; ++step) {
        // One or two unaries change, as one or two areas' evidence does.
        for (int k = 0; k <= step % 2; ++k) {
          const std::size_t v = rng() % (n * n);
          std::vector<double> t(card);
          for (double& x : t) x = u(rng);
          bp.setFactor(v, Factor({static_cast<VarId>(v)}, {card}, t));
        }
        const InferenceResult warm = bp.run();
        const InferenceResult cold = LoopyBP(bp.graph(), p).run();
        ASSERT_TRUE(warm.converged());
        ASSERT_TRUE(cold.converged());
        localUpdates += warm.updates;
        coldUpdates += cold.updates;
        for (VarId v = 0; v < n * n; ++v)
          for (std::size_t s = 0; s < card; ++s)
            ASSERT_NEAR(warm.marginals[v][s], cold.marginals[v][s], 1e-9) << "card " << card << " step " << step;
        ASSERT_NEAR(*warm.logZ, *cold.logZ, 1e-9) << "card " << card << " step " << step;
        if (factorBeliefs) {
          ASSERT_EQ(warm.factorMarginals.size(), cold.factorMarginals.size());
          for (std::size_t a = 0; a < cold.factorMarginals.size(); ++a)
            for (std::size_t i = 0; i < cold.factorMarginals[a].size(); ++i)
              ASSERT_NEAR(warm.factorMarginals[a][i], cold.factorMarginals[a][i], 1e-9);
        }
      }
      EXPECT_LT(localUpdates, coldUpdates) << "card " << card;
    }
  }
}

TEST(LoopyBPLocalWarmStart, ChangesThatAreNotLocalRecomputeEverything) {
  // A pairwise factor replaced (local since LoopyBP::extend came in), then new
  // evidence, which drops the kept state: the run still equals a cold one.
  std::mt19937_64 rng(3);
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  p.tolerance = 1e-12;
  p.factorBeliefs = false;
  LoopyBP bp(grid(5, 3, rng), p);
  bp.run();
  const std::size_t link = 25;  // the first pairwise factor
  bp.setFactor(link, Factor(bp.graph().factor(link).vars(), {3, 3}, {1, 2, 3, 4, 5, 6, 7, 8, 9}));
  Evidence e;
  e.clamp(4, 1);
  bp.setEvidence(e);
  const InferenceResult warm = bp.run();
  const InferenceResult cold = LoopyBP(bp.graph(), e, p).run();
  for (VarId v = 0; v < 25; ++v)
    for (std::size_t s = 0; s < 3; ++s) ASSERT_NEAR(warm.marginals[v][s], cold.marginals[v][s], 1e-9);
  EXPECT_NEAR(*warm.logZ, *cold.logZ, 1e-9);
}

// A local run skips the check of every message for zeros unless the last run wrote
// one: a zero message from a link with a zero, whose table is then replaced by a
// positive one, must not survive (the zero need not hold in the new model).
TEST(LoopyBPLocalWarmStart, AZeroMessageOfAReplacedLinkIsReset) {
  std::mt19937_64 rng(11);
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  p.tolerance = 1e-12;
  p.factorBeliefs = false;
  LoopyBP bp(grid(4, 3, rng), p);
  const std::size_t link = 16;  // the first pairwise factor, between x0 and x1
  // x1 = 2 is impossible whatever x0 is: the message into x1 has a zero.
  bp.setFactor(link, Factor(bp.graph().factor(link).vars(), {3, 3}, {1, 2, 3, 4, 5, 6, 0, 0, 0}));
  InferenceResult r = bp.run();
  ASSERT_EQ(r.marginals[1][2], 0.0);
  bp.setFactor(link, Factor(bp.graph().factor(link).vars(), {3, 3}, {1, 2, 3, 4, 5, 6, 7, 8, 9}));
  const InferenceResult warm = bp.run();
  const InferenceResult cold = LoopyBP(bp.graph(), p).run();
  EXPECT_GT(warm.marginals[1][2], 0.0);
  for (VarId v = 0; v < 16; ++v)
    for (std::size_t s = 0; s < 3; ++s) ASSERT_NEAR(warm.marginals[v][s], cold.marginals[v][s], 1e-9);
  EXPECT_NEAR(*warm.logZ, *cold.logZ, 1e-9);
}

// The arc-consistency domains behind InferenceResult::underflow are kept across runs
// only while the zeros stay where they were: a unary update that adds a hard zero must
// not have it reported as underflow.
TEST(LoopyBPLocal, UnderflowDomainsFollowTheZeros) {
  FactorGraph g;
  for (int i = 0; i < 2; ++i) g.addVariable(Variable("x" + std::to_string(i), 2));
  g.addFactor(Factor({0}, {2}, {0.5, 0.5}));
  g.addFactor(Factor({1}, {2}, {0.0, 1.0}));  // a zero marginal: the domains are computed
  g.addFactor(Factor({0, 1}, {2, 2}, {1.0, 2.0, 3.0, 4.0}));
  LoopyBPParams p;
  p.schedule = BPSchedule::Residual;
  LoopyBP bp(g, p);
  InferenceResult r = bp.run();
  EXPECT_EQ(r.marginals[1][0], 0.0);
  EXPECT_TRUE(r.underflow.empty());
  bp.setFactor(0, Factor({0}, {2}, {0.0, 1.0}));  // a new hard zero
  r = bp.run();
  EXPECT_EQ(r.marginals[0][0], 0.0);
  EXPECT_TRUE(r.underflow.empty());
  bp.setFactor(0, Factor({0}, {2}, {0.0, 3.0}));  // the same zeros: the domains are kept
  r = bp.run();
  EXPECT_EQ(r.marginals[0][0], 0.0);
  EXPECT_TRUE(r.underflow.empty());
}

}  // namespace
}  // namespace loci
