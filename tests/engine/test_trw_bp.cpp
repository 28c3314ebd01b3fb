// Tree-reweighted BP against exact inference: equal to the junction tree on trees and
// forests, log Z bounded from above on small random loopy models (brute force), close
// marginals on weakly coupled grids; the same with factors of arity 3 and 4 (exact on
// trees of factors, a bound on loopy ones); the appearance probabilities sum to n - 1
// per component; bad input is refused.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/approx/trw_bp.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/junction_tree.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

TreeReweightedBPParams tight() {
  TreeReweightedBPParams p;
  p.tolerance = 1e-13;
  return p;
}

class TrwOnTrees : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(TrwOnTrees, EqualsJunctionTree) {
  testing::RandomModels rm(GetParam());
  for (const FactorGraph& g : {rm.tree(15), rm.chain(9)}) {
    TreeReweightedBP trw(g, {}, tight());
    for (const auto& e : trw.edges()) EXPECT_DOUBLE_EQ(e.rho, 1.0);
    const InferenceResult r = trw.run();
    const InferenceResult exact = JunctionTree().run(g);
    ASSERT_EQ(r.stop, StopReason::Converged);
    EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 1e-9);
    EXPECT_NEAR(*r.logZ, *exact.logZ, 1e-9);
  }
}

TEST_P(TrwOnTrees, EqualsJunctionTreeWithEvidence) {
  testing::RandomModels rm(GetParam() + 100);
  const FactorGraph g = rm.tree(12);
  Evidence e;
  e.clamp(3, 1);
  const InferenceResult r = TreeReweightedBP(g, e, tight()).run();
  const InferenceResult exact = JunctionTree().run(g, e);
  EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 1e-9);
  EXPECT_NEAR(*r.logZ, *exact.logZ, 1e-9);
  EXPECT_NEAR(r.marginals[3][1], 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Seeds, TrwOnTrees, ::testing::Values(1, 2, 3, 4, 5));

class TrwBound : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(TrwBound, UpperBoundsLogZOnLoopyModels) {
  testing::RandomModels rm(GetParam());
  const FactorGraph grid = rm.grid(3, 3), dense = rm.dense(7, 14, 2);
  for (const FactorGraph* g : {&grid, &dense}) {
    TreeReweightedBPParams p = tight();
    p.damping = 0.3;
    const InferenceResult r = TreeReweightedBP(*g, {}, p).run();
    const InferenceResult exact = BruteForce().run(*g);
    ASSERT_EQ(r.stop, StopReason::Converged);
    EXPECT_GE(*r.logZ, *exact.logZ - 1e-9);
    for (const auto& m : r.marginals) {
      double s = 0.0;
      for (double x : m) s += x;
      EXPECT_NEAR(s, 1.0, 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TrwBound, ::testing::Range<std::uint64_t>(1, 21));

TEST(TrwBp, CloseToExactOnWeaklyCoupledGrids) {
  testing::RandomModelOptions o;
  o.logScale = 0.2;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.grid(6, 6);
    const InferenceResult r = TreeReweightedBP(g).run();
    const InferenceResult exact = JunctionTree().run(g);
    ASSERT_TRUE(r.converged());
    EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 0.03);  // measured 0.015 at most; BP is closer, TRW bounds
    EXPECT_GE(*r.logZ, *exact.logZ);
    EXPECT_LT(*r.logZ - *exact.logZ, 0.5);  // a bound, and not a loose one when coupling is weak
  }
}

TEST(TrwBp, AppearanceSumsToSpanningTreeSize) {
  testing::RandomModels rm(7);
  const FactorGraph g = rm.grid(4, 5);  // connected: 20 variables
  TreeReweightedBPParams p;
  p.spanningTrees = 37;
  TreeReweightedBP trw(g, {}, p);
  double sum = 0.0;
  for (const auto& e : trw.edges()) {
    EXPECT_GT(e.rho, 0.0);
    EXPECT_LE(e.rho, 1.0);
    sum += e.rho;
  }
  EXPECT_NEAR(sum, 19.0, 1e-12);
  EXPECT_EQ(trw.edges().size(), 31u);
}

TEST(TrwBp, MergesFactorsOnOnePair) {
  testing::RandomModels rm(9);
  FactorGraph g = rm.chain(4);
  g.addFactor(Factor({2, 1}, {g.variable(2).card(), g.variable(1).card()},
                     std::vector<double>(g.variable(1).card() * g.variable(2).card(), 2.5)));
  g.addFactor(Factor::scalar(3.0));
  const InferenceResult r = TreeReweightedBP(g, {}, tight()).run();
  const InferenceResult exact = JunctionTree().run(g);
  EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 1e-9);
  EXPECT_NEAR(*r.logZ, *exact.logZ, 1e-9);
}

TEST(TrwBp, ReportsWhyItStopped) {
  testing::RandomModels rm(3);
  const FactorGraph g = rm.grid(5, 5);
  TreeReweightedBPParams p;
  p.maxIterations = 2;
  p.tolerance = 1e-15;
  const InferenceResult r = TreeReweightedBP(g, {}, p).run();
  EXPECT_EQ(r.stop, StopReason::IterationLimit);
  EXPECT_EQ(r.iterations, 2u);
  EXPECT_EQ(r.updates, 2u * 2u * 40u);
  EXPECT_GT(r.maxDiff, 0.0);
}

TEST(TrwBp, RefusesBadInput) {
  testing::RandomModels rm(4);
  FactorGraph g = rm.chain(3);
  TreeReweightedBPParams p;
  p.damping = 1.0;
  EXPECT_THROW(TreeReweightedBP(g, {}, p), InvalidArgument);
  p = {};
  p.spanningTrees = 0;
  EXPECT_THROW(TreeReweightedBP(g, {}, p), InvalidArgument);
  FactorGraph z = rm.chain(2);
  z.addFactor(Factor({0}, {z.variable(0).card()}, std::vector<double>(z.variable(0).card(), 0.0)));
  EXPECT_THROW(TreeReweightedBP(z).run(), InconsistentEvidence);
  // A factor of arity 3 that is zero everywhere, and one that the evidence zeroes.
  const std::vector<std::size_t> cards = g.cards();
  FactorGraph zero = g;
  zero.addFactor(Factor({0, 1, 2}, cards, std::vector<double>(cards[0] * cards[1] * cards[2], 0.0)));
  EXPECT_THROW(TreeReweightedBP(zero).run(), InconsistentEvidence);
  std::vector<double> one(cards[0] * cards[1] * cards[2], 0.0);
  one[0] = 1.0;  // only x = (0, 0, 0)
  g.addFactor(Factor({0, 1, 2}, cards, one));
  Evidence e;
  e.clamp(2, 1);
  EXPECT_THROW(TreeReweightedBP(g, e).run(), InconsistentEvidence);
  EXPECT_NO_THROW(TreeReweightedBP(g).run());
}

// Factors of arity 3 and 4, through the hidden-variable encoding.
class TrwHigherArity : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(TrwHigherArity, ExactOnTreesOfFactors) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.2;
  testing::RandomModels rm(GetParam(), o);
  for (std::size_t arity : {3, 4}) {
    FactorGraph g = rm.factorTree(4, arity);
    // Factors within another's scope are absorbed into it, so these close no cycle.
    const Factor first = g.factor(0);
    const std::vector<VarId> pair{first.vars()[0], first.vars()[2]};
    const std::vector<std::size_t> pairCards{first.cards()[0], first.cards()[2]};
    std::vector<double> pairValues(pairCards[0] * pairCards[1]);
    for (std::size_t i = 0; i < pairValues.size(); ++i) pairValues[i] = i == 1 ? 0.0 : 0.5 + double(i);
    g.addFactor(Factor(pair, pairCards, pairValues));
    std::vector<double> again(first.size());
    for (std::size_t i = 0; i < again.size(); ++i) again[i] = 2.0 - double(i % 3) * 0.5;
    g.addFactor(Factor(first.vars(), first.cards(), again));
    TreeReweightedBP trw(g, {}, tight());
    for (const auto& e : trw.edges()) EXPECT_DOUBLE_EQ(e.rho, 1.0);  // the encoding is a tree
    const InferenceResult r = trw.run();
    const InferenceResult exact = JunctionTree().run(g);
    ASSERT_EQ(r.stop, StopReason::Converged);
    ASSERT_EQ(r.marginals.size(), g.numVariables());
    EXPECT_LT(maxMarginalDiff(r.marginals, exact.marginals), 1e-9);
    EXPECT_NEAR(*r.logZ, *exact.logZ, 1e-9);
  }
}

TEST_P(TrwHigherArity, UpperBoundsLogZOnLoopyModels) {
  testing::RandomModelOptions o;
  o.zeroProbability = GetParam() % 2 == 0 ? 0.0 : 0.2;
  testing::RandomModels rm(GetParam(), o);
  const FactorGraph g = rm.dense(6, 7, 4);
  InferenceResult exact;
  try {
    exact = BruteForce().run(g);
  } catch (const InconsistentEvidence&) {  // the zeros made Z = 0: TRW must say so too
    EXPECT_THROW(TreeReweightedBP(g, {}, tight()).run(), InconsistentEvidence);
    return;
  }
  TreeReweightedBPParams p = tight();
  p.damping = 0.3;
  const InferenceResult r = TreeReweightedBP(g, {}, p).run();
  ASSERT_EQ(r.marginals.size(), g.numVariables());
  for (const auto& m : r.marginals) {
    double s = 0.0;
    for (double x : m) s += x;
    EXPECT_NEAR(s, 1.0, 1e-12);
  }
  if (r.converged()) {
    EXPECT_GE(*r.logZ, *exact.logZ - 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, TrwHigherArity, ::testing::Range<std::uint64_t>(1, 41));

}  // namespace
}  // namespace loci
