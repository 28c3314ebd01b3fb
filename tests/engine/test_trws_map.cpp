// TRW-S MAP against exact MAP: on small random loopy models with hard zeros the bound is
// at least the brute-force maximum, which is at least the labelling's score; on trees
// and forests (also of factors of arity 3) the gap closes at the junction tree's MAP;
// on attractive binary grids, whose LP relaxation is tight, the labelling is certified
// and equal to brute force; with evidence; the final polish never lowers a score; a
// zero model and bad parameters are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "engine/approx/trws_map.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/junction_tree.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

constexpr double kTol = 1e-9;

JunctionTreeParams mapOnly() {
  JunctionTreeParams p;
  p.map = true;
  return p;
}

// Brute force's largest log score, or -inf when every assignment has probability 0.
double bruteMax(const FactorGraph& g, const Evidence& e = {}) {
  try {
    return BruteForce().run(g, e).map.value().logScore;
  } catch (const InconsistentEvidence&) {
    return -std::numeric_limits<double>::infinity();
  }
}

void expectSandwich(const FactorGraph& g, const std::string& what) {
  const double best = bruteMax(g);
  InferenceResult r;
  try {
    r = TrwsMap(g).run();
  } catch (const InconsistentEvidence&) {
    EXPECT_EQ(best, -std::numeric_limits<double>::infinity()) << what << ": refused a feasible model";
    return;
  }
  ASSERT_TRUE(r.map && r.map->upperBound) << what;
  const MapResult& m = *r.map;
  EXPECT_FALSE(std::isnan(*m.upperBound)) << what;
  EXPECT_FALSE(std::isnan(m.logScore)) << what;
  EXPECT_GE(*m.upperBound, best - kTol) << what;
  EXPECT_LE(m.logScore, best + kTol) << what;
  const double score = g.logScore(m.assignment);
  if (std::isinf(score))
    EXPECT_EQ(m.logScore, score) << what;
  else
    EXPECT_NEAR(m.logScore, score, 1e-12) << what;
  EXPECT_EQ(m.feasible, m.logScore > -std::numeric_limits<double>::infinity()) << what;
  if (m.exact) {
    EXPECT_NEAR(m.logScore, best, 1e-6) << what << ": certified but not optimal";
  }
  // The polish (iterated conditional modes) never lowers the score, nor moves the bound.
  TrwsMapParams raw;
  raw.polish = false;
  const InferenceResult u = TrwsMap(g, {}, raw).run();
  EXPECT_GE(m.logScore, u.map->logScore) << what;
  EXPECT_EQ(*m.upperBound, *u.map->upperBound) << what;
}

class TrwsSandwich : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(TrwsSandwich, BoundAboveMaximumAboveLabellingWithHardZeros) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.25;
  o.maxCard = 4;
  testing::RandomModels rm(GetParam(), o);
  expectSandwich(rm.grid(3, 3), "grid 3x3");
  expectSandwich(rm.dense(7, 14, 2), "dense pairwise");
  expectSandwich(rm.dense(6, 9, 3), "dense of arity 3");
}

INSTANTIATE_TEST_SUITE_P(Seeds, TrwsSandwich, ::testing::Range<std::uint64_t>(1, 31));

// Larger random models, where the relaxation is not tight and the decoding not locally
// optimal: the polish must raise some labellings, and never lower one.
TEST(TrwsMap, PolishRaisesSomeLabellings) {
  int gains = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    testing::RandomModelOptions o;
    o.maxCard = 3;
    testing::RandomModels rm(seed, o);
    for (const FactorGraph& g : {rm.grid(8, 8), rm.dense(40, 120, 2)}) {
      TrwsMapParams raw;
      raw.polish = false;
      const InferenceResult p = TrwsMap(g).run(), u = TrwsMap(g, {}, raw).run();
      EXPECT_GE(p.map->logScore, u.map->logScore) << "seed " << seed;
      EXPECT_NEAR(p.map->logScore, g.logScore(p.map->assignment), 1e-9) << "seed " << seed;
      EXPECT_LE(p.map->logScore, *p.map->upperBound + kTol * std::abs(*p.map->upperBound)) << "seed " << seed;
      gains += p.map->logScore > u.map->logScore + kTol ? 1 : 0;
    }
  }
  std::cout << "the polish raised " << gains << " of 40 labellings\n";
  EXPECT_GT(gains, 0);
}

// A forest: two random trees side by side, and an isolated variable.
FactorGraph forest(testing::RandomModels& rm) {
  const FactorGraph a = rm.tree(8), b = rm.chain(6);
  FactorGraph g;
  for (const FactorGraph* part : {&a, &b})
    for (const Variable& v : part->variables())
      g.addVariable(Variable(v.name() + (part == &a ? "a" : "b"), v.card()));
  const VarId lone = g.addVariable(Variable("lone", 3));
  g.addFactor(Factor({lone}, {3}, {0.2, 0.5, 0.3}));
  for (const Factor& f : a.factors()) g.addFactor(f);
  const auto shift = static_cast<VarId>(a.numVariables());
  for (const Factor& f : b.factors()) {
    std::vector<VarId> vars = f.vars();
    for (VarId& v : vars) v += shift;
    g.addFactor(Factor(vars, f.cards(), f.values()));
  }
  return g;
}

class TrwsOnTrees : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(TrwsOnTrees, CertifiedAtTheJunctionTreeMap) {
  testing::RandomModelOptions o;
  o.zeroProbability = 0.1;
  testing::RandomModels rm(GetParam(), o);
  const FactorGraph tree = rm.tree(20), chain = rm.chain(12), f = forest(rm), hyper = rm.factorTree(6, 3);
  for (const FactorGraph* g : {&tree, &chain, &f, &hyper}) {
    const InferenceResult r = TrwsMap(*g).run();
    const MapResult jt = JunctionTree(mapOnly()).run(*g).map.value();
    ASSERT_TRUE(r.map);
    EXPECT_EQ(r.stop, StopReason::Converged);
    EXPECT_TRUE(r.map->exact);
    EXPECT_NEAR(r.map->logScore, jt.logScore, 1e-9);
    EXPECT_NEAR(*r.map->gap(), 0.0, 1e-9 * std::max(1.0, std::abs(jt.logScore)));
  }
}

TEST_P(TrwsOnTrees, WithEvidence) {
  testing::RandomModels rm(GetParam() + 50);
  const FactorGraph g = rm.tree(12);
  Evidence e;
  e.clamp(4, 1);
  e.likelihood(7, std::vector<double>(g.variable(7).card(), 0.5));
  const InferenceResult r = TrwsMap(g, e).run();
  EXPECT_TRUE(r.map->exact);
  EXPECT_EQ(r.map->assignment.at(4), 1u);
  EXPECT_NEAR(r.map->logScore, bruteMax(g, e), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Seeds, TrwsOnTrees, ::testing::Range<std::uint64_t>(1, 11));

// An attractive binary grid: random fields exp(h_i x_i), couplings exp(w [x_i = x_j])
// with w > 0 (submodular, so the LP relaxation is tight).
FactorGraph attractiveGrid(std::uint64_t seed, std::size_t rows, std::size_t cols) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> field(0.0, 1.0);
  std::uniform_real_distribution<double> coupling(0.1, 1.5);
  FactorGraph g;
  for (std::size_t i = 0; i < rows * cols; ++i) g.addVariable(Variable("x" + std::to_string(i), 2));
  for (VarId v = 0; v < rows * cols; ++v) g.addFactor(Factor({v}, {2}, {1.0, std::exp(field(rng))}));
  auto couple = [&](VarId a, VarId b) {
    const double s = std::exp(coupling(rng));
    g.addFactor(Factor({a, b}, {2, 2}, {s, 1.0, 1.0, s}));
  };
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const auto v = static_cast<VarId>(r * cols + c);
      if (c + 1 < cols) couple(v, v + 1);
      if (r + 1 < rows) couple(v, static_cast<VarId>(v + cols));
    }
  return g;
}

TEST(TrwsMap, CertifiedOnAttractiveLoopyGrids) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const FactorGraph g = attractiveGrid(seed, 4, 4);
    const InferenceResult r = TrwsMap(g).run();
    EXPECT_EQ(r.stop, StopReason::Converged) << "seed " << seed;
    EXPECT_TRUE(r.map->exact) << "seed " << seed;
    EXPECT_NEAR(r.map->logScore, bruteMax(g), 1e-9) << "seed " << seed;
  }
}

TEST(TrwsMap, BoundNeverBelowTheMaximumOnFrustratedModels) {
  // A frustrated triangle: no labelling satisfies all three "differ" couplings, and
  // the LP relaxation is not tight; the bound still holds and is not certified.
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable("s" + std::to_string(i), 2));
  for (auto [a, b] : {std::pair<VarId, VarId>{0, 1}, {1, 2}, {0, 2}})
    g.addFactor(Factor({a, b}, {2, 2}, {1.0, std::exp(1.0), std::exp(1.0), 1.0}));
  const InferenceResult r = TrwsMap(g).run();
  EXPECT_GE(*r.map->upperBound, bruteMax(g) - kTol);
  EXPECT_FALSE(r.map->exact);
  EXPECT_NE(r.stop, StopReason::Converged);
}

TEST(TrwsMap, RefusesZeroModelsAndBadParameters) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  g.addVariable(Variable("b", 2));
  g.addFactor(Factor({0, 1}, {2, 2}, {0.0, 1.0, 1.0, 0.0}));  // a != b
  g.addFactor(Factor({0}, {2}, {1.0, 0.0}));                // a = 0
  g.addFactor(Factor({1}, {2}, {1.0, 0.0}));                // b = 0
  EXPECT_THROW(TrwsMap(g).run(), InconsistentEvidence);
  FactorGraph h;
  h.addVariable(Variable("a", 2));
  h.addVariable(Variable("b", 2));
  h.addFactor(Factor({0, 1}, {2, 2}, {0.0, 1.0, 1.0, 0.0}));
  Evidence e;
  e.clamp(0, 1);
  e.clamp(1, 1);
  EXPECT_THROW(TrwsMap(h, e).run(), InconsistentEvidence);
  TrwsMapParams p;
  p.maxIterations = 0;
  EXPECT_THROW(TrwsMap(h, {}, p), InvalidArgument);
  p = {};
  p.gapTolerance = -1.0;
  EXPECT_THROW(TrwsMap(h, {}, p), InvalidArgument);
}

TEST(TrwsMap, LimitsAreReported) {
  testing::RandomModels rm(3);
  const FactorGraph g = rm.grid(4, 4);
  TrwsMapParams p;
  p.maxIterations = 1;
  p.gapTolerance = 0.0;
  const InferenceResult r = TrwsMap(g, {}, p).run();
  EXPECT_EQ(r.iterations, 1u);
  EXPECT_TRUE(r.stop == StopReason::IterationLimit || r.stop == StopReason::Converged);
  p.maxIterations = 1000;
  p.maxSeconds = 0.0;
  EXPECT_EQ(TrwsMap(g, {}, p).run().stop, StopReason::TimeLimit);
}

}  // namespace
}  // namespace loci
