#include "engine/exact/junction_tree.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

using testing::RandomModelOptions;
using testing::RandomModels;

void expectSameFactorMarginals(const InferenceResult& a, const InferenceResult& b, double tol) {
  ASSERT_EQ(a.factorMarginals.size(), b.factorMarginals.size());
  for (std::size_t i = 0; i < a.factorMarginals.size(); ++i)
    EXPECT_TRUE(a.factorMarginals[i].equals(b.factorMarginals[i], tol)) << "factor " << i << "\n"
                                                                        << a.factorMarginals[i] << b.factorMarginals[i];
}

// JT sum-product and max-product against enumeration on one model.
void crossCheck(const FactorGraph& g, const Evidence& e, const std::string& what) {
  SCOPED_TRACE(what);
  JunctionTreeParams p;
  p.map = true;
  const InferenceResult jt = JunctionTree(p).run(g, e);
  const InferenceResult bf = BruteForce().run(g, e);
  EXPECT_EQ(jt.method, "jt");
  EXPECT_EQ(jt.stop, StopReason::Exact);
  ASSERT_TRUE(jt.logZ && bf.logZ);
  EXPECT_NEAR(*jt.logZ, *bf.logZ, 1e-10);
  EXPECT_LE(maxMarginalDiff(jt.marginals, bf.marginals), 1e-10);
  expectSameFactorMarginals(jt, bf, 1e-10);
  ASSERT_TRUE(jt.map && bf.map);
  // Ties may pick different assignments: compare scores, and check feasibility.
  EXPECT_NEAR(jt.map->logScore, bf.map->logScore, 1e-9);
  EXPECT_TRUE(jt.map->feasible);
  const FactorGraph gc = e.empty() ? g : condition(g, e);
  EXPECT_NEAR(gc.logScore(jt.map->assignment), bf.map->logScore, 1e-9);
  ASSERT_TRUE(jt.map->logProbability);
  EXPECT_NEAR(*jt.map->logProbability, *bf.map->logProbability, 1e-9);
  for (auto [v, s] : e.hard()) EXPECT_EQ(jt.map->assignment[v], s);
}

struct Shape {
  const char* name;
  std::function<FactorGraph(RandomModels&)> make;
};

std::vector<Shape> shapes() {
  return {
      {"chain", [](RandomModels& r) { return r.chain(9); }},
      {"tree", [](RandomModels& r) { return r.tree(10); }},
      {"grid", [](RandomModels& r) { return r.grid(3, 4); }},
      {"dense", [](RandomModels& r) { return r.dense(8, 9, 4); }},
      {"dense-small", [](RandomModels& r) { return r.dense(5, 3, 2); }},
  };
}

TEST(JunctionTree, MatchesBruteForceOnRandomModels) {
  RandomModelOptions o;
  o.minCard = 1;
  o.maxCard = 4;
  o.zeroProbability = 0.15;
  for (const Shape& s : shapes())
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      RandomModels rm(seed * 31 + 5, o);
      FactorGraph g = s.make(rm);
      try {
        crossCheck(g, {}, std::string(s.name) + " seed " + std::to_string(seed));
      } catch (const InconsistentEvidence&) {
        // Hard zeros can make Z = 0; then both must refuse.
        EXPECT_THROW(BruteForce().run(g), InconsistentEvidence);
      }
    }
}

TEST(JunctionTree, EveryOrderingGivesTheSameAnswer) {
  RandomModelOptions o;
  o.maxCard = 3;
  RandomModels rm(99, o);
  const FactorGraph g = rm.grid(3, 3);
  const InferenceResult bf = BruteForce().run(g);
  for (Ordering ord : {Ordering::Amd, Ordering::Camd, Ordering::MinFill, Ordering::MinDegree, Ordering::MinWeight,
                       Ordering::Best}) {
    JunctionTreeParams p;
    p.ordering.method = ord;
    const InferenceResult jt = JunctionTree(p).run(g);
    EXPECT_NEAR(*jt.logZ, *bf.logZ, 1e-10) << toString(ord);
    EXPECT_LE(maxMarginalDiff(jt.marginals, bf.marginals), 1e-10) << toString(ord);
  }
}

TEST(JunctionTree, HardAndSoftEvidence) {
  RandomModelOptions o;
  o.maxCard = 3;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    RandomModels rm(seed, o);
    const FactorGraph g = rm.grid(3, 3);
    Evidence e;
    e.clamp(static_cast<VarId>(rm.uniform(0, 8)), 0);
    e.clamp(static_cast<VarId>(rm.uniform(0, 8)), 1 % g.variable(0).card());
    const VarId soft = static_cast<VarId>(rm.uniform(0, 8));
    std::vector<double> w(g.variable(soft).card());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.1 + static_cast<double>(rm.uniform(0, 9));
    e.likelihood(soft, w);
    Evidence valid;
    for (auto [v, s] : e.hard())
      if (s < g.variable(v).card()) valid.clamp(v, s);
    for (const auto& [v, ws] : e.soft()) valid.likelihood(v, ws);
    crossCheck(g, valid, "evidence seed " + std::to_string(seed));
  }
}

TEST(JunctionTree, ClampedVariablesDoNotWidenCliques) {
  RandomModels rm(4);
  const FactorGraph g = rm.grid(4, 4);
  Evidence e;
  for (VarId v = 4; v < 8; ++v) e.clamp(v, 0);  // a whole row: cuts the grid in two
  JunctionTreeParams p;
  p.ordering.method = Ordering::MinFill;
  const JunctionTree jt(p);
  EXPECT_LT(jt.plan(g, e).cost().width, jt.plan(g).cost().width);
  crossCheck(g, e, "clamped row");
}

TEST(JunctionTree, InconsistentEvidenceNamesIt) {
  FactorGraph g;
  g.addVariable(Variable("door", {"open", "closed"}));
  g.addVariable(Variable("light", {"on", "off"}));
  g.addFactor(Factor({0, 1}, {2, 2}, {1.0, 0.0, 0.0, 1.0}));  // door=open <=> light=on
  Evidence e;
  e.clamp(0, 0);
  e.clamp(1, 1);
  try {
    JunctionTree().run(g, e);
    FAIL() << "expected InconsistentEvidence";
  } catch (const InconsistentEvidence& ex) {
    const std::string msg = ex.what();
    EXPECT_NE(msg.find("door=open"), std::string::npos) << msg;
    EXPECT_NE(msg.find("light=off"), std::string::npos) << msg;
  }
  JunctionTreeParams mapOnly;
  mapOnly.marginals = false;
  mapOnly.map = true;
  EXPECT_THROW(JunctionTree(mapOnly).run(g, e), InconsistentEvidence);
}

TEST(JunctionTree, ZeroModelWithoutEvidenceThrows) {
  FactorGraph g;
  g.addVariable(Variable("a", 2));
  g.addFactor(Factor({0}, {2}, {0.0, 0.0}));
  EXPECT_THROW(JunctionTree().run(g), InconsistentEvidence);
}

TEST(JunctionTree, RefusesTooLargeModelsWithSizeAndWidth) {
  // A 5x5 binary grid has width 5: the largest clique table has 2^6 = 64 entries.
  RandomModelOptions o;
  o.minCard = o.maxCard = 2;
  RandomModels rm(3, o);
  const FactorGraph g = rm.grid(5, 5);
  JunctionTreeParams p;
  p.ordering.method = Ordering::MinFill;
  p.maxCliqueEntries = 16;
  const EliminationCost cost = JunctionTree(p).plan(g).cost();
  try {
    JunctionTree(p).run(g);
    FAIL() << "expected ModelTooLarge";
  } catch (const ModelTooLarge& ex) {
    const std::string msg = ex.what();
    std::ostringstream size;
    size << cost.maxCliqueEntries;
    EXPECT_NE(msg.find(" " + size.str() + " entries"), std::string::npos) << msg;
    EXPECT_NE(msg.find("width " + std::to_string(cost.width)), std::string::npos) << msg;
  }
  // Within the limit it runs.
  p.maxCliqueEntries = cost.maxCliqueEntries;
  EXPECT_NO_THROW(JunctionTree(p).run(g));
}

TEST(JunctionTree, RefusesAWideGridWithoutTryingEveryOrderToTheEnd) {
  // 100 x 100: width about 100, far above any limit; the refusal names size and width.
  RandomModelOptions o;
  o.minCard = o.maxCard = 2;
  o.unaries = false;
  RandomModels rm(1, o);
  const FactorGraph g = rm.grid(100, 100);
  try {
    JunctionTree().run(g);
    FAIL() << "expected ModelTooLarge";
  } catch (const ModelTooLarge& ex) {
    EXPECT_NE(std::string(ex.what()).find("width"), std::string::npos) << ex.what();
  }
}

TEST(JunctionTree, HubWithManyChildren) {
  // A star: the centre's clique receives 16 messages (grouped before entering it).
  RandomModelOptions o;
  o.minCard = 2;
  o.maxCard = 2;
  o.zeroProbability = 0.1;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    RandomModels rm(seed, o);
    FactorGraph g;
    for (int i = 0; i < 17; ++i) g.addVariable(Variable("x" + std::to_string(i), 2));
    std::normal_distribution<double> n(0.0, 1.0);
    for (VarId leaf = 1; leaf < 17; ++leaf)
      g.addFactor(Factor({0, leaf}, {2, 2}, {std::exp(n(rm.rng())), std::exp(n(rm.rng())), std::exp(n(rm.rng())), 0.5}));
    crossCheck(g, {}, "star seed " + std::to_string(seed));
  }
}

TEST(JunctionTree, EmptyModelAndFullyClampedModel) {
  const InferenceResult empty = JunctionTree().run(FactorGraph());
  EXPECT_TRUE(empty.marginals.empty());
  EXPECT_NEAR(*empty.logZ, 0.0, 0.0);
  // Every variable clamped: all factors become constants, Z is their product.
  RandomModels rm(21);
  const FactorGraph g = rm.chain(4);
  Evidence e;
  for (VarId v = 0; v < 4; ++v) e.clamp(v, v % g.variable(v).card());
  crossCheck(g, e, "fully clamped");
}

TEST(JunctionTree, NoUnderflowOnLongChains) {
  // 3000 tiny factors: Z is far below the smallest double, log Z must stay exact.
  FactorGraph g;
  const std::size_t n = 3000;
  for (std::size_t i = 0; i < n; ++i) g.addVariable(Variable("x" + std::to_string(i), 2));
  for (VarId i = 0; i + 1 < n; ++i) g.addFactor(Factor({i, i + 1}, {2, 2}, {1e-3, 2e-3, 3e-3, 4e-3}));
  const InferenceResult r = JunctionTree().run(g);
  // Independent computation: transfer-matrix product in log space.
  double a0 = 0.0, a1 = 0.0;  // log of the forward vector
  const double m[2][2] = {{1e-3, 3e-3}, {2e-3, 4e-3}};  // m[x_i][x_{i+1}], first variable fastest
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double b0 = logAdd(a0 + std::log(m[0][0]), a1 + std::log(m[1][0]));
    const double b1 = logAdd(a0 + std::log(m[0][1]), a1 + std::log(m[1][1]));
    a0 = b0;
    a1 = b1;
  }
  ASSERT_TRUE(r.logZ);
  EXPECT_LT(*r.logZ, -10000.0);
  EXPECT_NEAR(*r.logZ, logAdd(a0, a1), 1e-8 * std::abs(*r.logZ));
  for (const auto& mv : r.marginals)
    for (double p : mv) EXPECT_TRUE(std::isfinite(p));
}

TEST(JunctionTree, HugeFactorValuesDoNotOverflow) {
  // Entries near 1e300 multiplied in one clique would overflow without rescaling.
  FactorGraph g;
  for (int i = 0; i < 3; ++i) g.addVariable(Variable("x" + std::to_string(i), 2));
  for (int k = 0; k < 4; ++k) g.addFactor(Factor({0, 1, 2}, {2, 2, 2}, {1e300, 1e-300, 1, 5e299, 2, 3, 1e250, 1e280}));
  const InferenceResult jt = JunctionTree().run(g);
  const InferenceResult bf = BruteForce().run(g);
  EXPECT_NEAR(*jt.logZ, *bf.logZ, 1e-10 * std::abs(*bf.logZ));
  EXPECT_LE(maxMarginalDiff(jt.marginals, bf.marginals), 1e-10);
}

TEST(JunctionTree, LogSpaceFactorsAndIsolatedVariables) {
  RandomModels rm(17);
  FactorGraph g = rm.chain(4);
  g.addVariable(Variable("lonely", 3));  // no factor: uniform, contributes log 3
  g.addFactor(Factor({1, 2}, {g.variable(1).card(), g.variable(2).card()},
                     std::vector<double>(g.variable(1).card() * g.variable(2).card(), 0.5))
                  .toLog());
  crossCheck(g, {}, "log-space factor and isolated variable");
}

}  // namespace
}  // namespace loci
