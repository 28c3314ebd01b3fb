// Incremental updates (warm-started BP, messages carried over by name across structural
// changes) give the beliefs of a full rebuild with a cold BP run, to 1e-6, and on
// tree-shaped area graphs the exact junction-tree marginals; LoopyBP::setMessage seeds.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "engine/base/error.h"
#include "engine/exact/junction_tree.h"
#include "map/conceptual_map.h"
#include "sim/map_demo.h"
#include "tests/map/map_fixtures.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

using namespace maptest;

ConceptualMapParams tight(bool incremental) {
  ConceptualMapParams p;
  p.incremental = incremental;
  p.bp.tolerance = 1e-12;
  p.bp.maxIterations = 5000;
  return p;
}

// Largest difference of the marginals of same-named variables (both graphs must hold
// the same variables).
double maxDiffByName(const ConceptualMap& a, const ConceptualMap& b) {
  const FactorGraph& ga = a.graph().graph();
  const FactorGraph& gb = b.graph().graph();
  EXPECT_EQ(ga.numVariables(), gb.numVariables());
  double d = 0.0;
  for (VarId v = 0; v < ga.numVariables(); ++v) {
    const auto w = gb.find(ga.variable(v).name());
    if (!w) {
      ADD_FAILURE() << ga.variable(v).name() << " missing";
      return 1.0;
    }
    for (std::size_t s = 0; s < ga.variable(v).card(); ++s)
      d = std::max(d, std::abs(a.result().marginals[v][s] - b.result().marginals[*w][s]));
  }
  return d;
}

double maxDiffToExact(const ConceptualMap& m) {
  const InferenceResult exact = JunctionTree().run(m.graph().graph());
  return maxMarginalDiff(m.result().marginals, exact.marginals);
}

TEST(ConceptualMapIncremental, DemoWalkEqualsRebuildAndJunctionTree) {
  const KnowledgeBase kb = MapDemo::knowledgeBase();
  const DefaultKnowledge& k = kb.knowledge();
  const FloorPlan plan = MapDemo::floorPlan(k);
  const SensorModel sensors = MapDemo::sensors(k);
  ExplorationSimulatorParams sp;
  sp.seed = 7;
  const auto steps = ExplorationSimulator(plan, k, sensors, sp).run();
  ConceptualMap inc(k, tight(true)), full(k, tight(false));
  std::size_t structural = 0, evidence = 0, exactChecks = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const UpdateReport ri = inc.applyAll(steps[i].updates);
    const UpdateReport rf = full.applyAll(steps[i].updates);
    EXPECT_EQ(rf.kind, UpdateReport::Kind::Rebuild);
    structural += ri.kind == UpdateReport::Kind::Structural;
    evidence += ri.kind == UpdateReport::Kind::Evidence;
    ASSERT_TRUE(ri.converged && rf.converged) << "step " << i;
    ASSERT_LT(maxDiffByName(inc, full), 1e-6) << "step " << i;
    if ((i % 10 == 0 || i + 1 == steps.size()) && isForest(inc)) {
      EXPECT_LT(maxDiffToExact(inc), 1e-6) << "step " << i;
      ++exactChecks;
    }
  }
  // The walk exercises both kinds of update, and the building's area graph is a tree.
  EXPECT_GT(structural, 10u);
  EXPECT_GT(evidence, 50u);
  EXPECT_GT(exactChecks, 10u);
  EXPECT_GE(inc.areas().size(), 15u);
}

TEST(ConceptualMapIncremental, LoopyGridWithMergesAndSplitsEqualsRebuild) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    ConceptualMap inc(k, tight(true)), full(k, tight(false));
    std::size_t merges = 0, splits = 0, seeded = 0;
    bool loopy = false;
    for (const InstanceUpdate& u : gridScenario(seed, k)) {
      const std::size_t before = inc.areas().size();
      const UpdateReport ri = inc.apply(u);
      full.apply(u);
      if (inc.areas().size() < before && ri.kind == UpdateReport::Kind::Structural) ++merges;
      if (inc.areas().size() > before && std::holds_alternative<MarkDoor>(u.get())) ++splits;
      seeded += ri.seededMessages;
      loopy = loopy || !isForest(inc);
      ASSERT_TRUE(ri.converged);
      ASSERT_LT(maxDiffByName(inc, full), 1e-6) << "seed " << seed << " after " << u;
    }
    EXPECT_TRUE(loopy);
    EXPECT_GT(merges, 0u) << seed;
    EXPECT_GT(seeded, 0u);
    (void)splits;
  }
}

TEST(LoopyBPSetMessage, SeedingConvergedMessagesGivesTheSameFixedPointAtOnce) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    testing::RandomModelOptions o;
    o.logScale = 0.5;
    const FactorGraph g = testing::RandomModels(seed, o).grid(3, 3);
    LoopyBPParams p;
    p.tolerance = 1e-12;
    LoopyBP a(g, p);
    const InferenceResult ra = a.run();
    ASSERT_TRUE(ra.converged());
    LoopyBP b(g, p);
    for (std::size_t f = 0; f < g.numFactors(); ++f) {
      if (g.factor(f).arity() < 2) continue;
      for (VarId v : g.factor(f).vars()) b.setMessage(f, v, a.message(f, v));
    }
    const InferenceResult rb = b.run();
    EXPECT_LE(rb.iterations, 2u);
    EXPECT_LT(maxMarginalDiff(ra.marginals, rb.marginals), 1e-9);
    EXPECT_THROW(b.setMessage(0, 0, {1.0}), InvalidArgument);
  }
}

}  // namespace
}  // namespace loci
