// The conceptual map infers on the category graph (leaves summed out, map/area_leaves.h):
// its beliefs and log Z must be those of BP on the full graph, exact on forests, and
// impossible evidence is refused with the variable's name.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/base/error.h"
#include "engine/exact/junction_tree.h"
#include "engine/approx/loopy_bp.h"
#include "map/conceptual_map.h"
#include "sim/map_demo.h"
#include "tests/map/map_fixtures.h"

namespace loci {
namespace {

using namespace maptest;

LoopyBPParams tightBP() {
  LoopyBPParams p;
  p.tolerance = 1e-12;
  p.maxIterations = 5000;
  return p;
}

TEST(ConceptualMapCategoryGraph, BeliefsAndLogZEqualBPOnTheFullGraph) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  ConceptualMapParams mp;
  mp.bp = tightBP();
  std::size_t checks = 0, loopy = 0;
  for (std::uint64_t seed : {4u, 5u}) {
    ConceptualMap m(k, mp);
    const std::vector<InstanceUpdate> us = gridScenario(seed, k);
    for (std::size_t i = 0; i < us.size(); ++i) {
      m.apply(us[i]);
      if (i % 7 != 0 && i + 1 != us.size()) continue;
      // BP on the full graph (properties and counts as variables), cold.
      const InferenceResult full = LoopyBP(m.graph().graph(), tightBP()).run();
      ASSERT_TRUE(full.converged());
      const InferenceResult& r = m.result();
      EXPECT_LT(maxMarginalDiff(r.marginals, full.marginals), 1e-8) << "seed " << seed << " step " << i;
      ASSERT_TRUE(r.logZ && full.logZ);
      EXPECT_NEAR(*r.logZ, *full.logZ, 1e-7 * std::max(1.0, std::abs(*full.logZ)));
      loopy += !isForest(m);
      ++checks;
    }
  }
  EXPECT_GT(checks, 10u);
  EXPECT_GT(loopy, 0u);
}

TEST(ConceptualMapCategoryGraph, LogZIsExactOnForests) {
  const KnowledgeBase kb = MapDemo::knowledgeBase();
  const DefaultKnowledge& k = kb.knowledge();
  const FloorPlan plan = MapDemo::floorPlan(k);
  const SensorModel sensors = MapDemo::sensors(k);
  ExplorationSimulatorParams sp;
  sp.seed = 3;
  ConceptualMapParams mp;
  mp.bp = tightBP();
  ConceptualMap m(k, mp);
  std::size_t checks = 0;
  const auto steps = ExplorationSimulator(plan, k, sensors, sp).run();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    m.applyAll(steps[i].updates);
    if (i % 15 != 0 || !isForest(m)) continue;
    const InferenceResult exact = JunctionTree().run(m.graph().graph());
    EXPECT_NEAR(m.result().logZ.value(), exact.logZ.value(), 1e-8 * std::max(1.0, std::abs(*exact.logZ)));
    EXPECT_LT(maxMarginalDiff(m.result().marginals, exact.marginals), 1e-8);
    ++checks;
  }
  EXPECT_GT(checks, 3u);
}

TEST(ConceptualMapCategoryGraph, ImpossibleEvidenceNamesTheVariable) {
  const KnowledgeBase kb = siteKb();
  ConceptualMap m(kb.knowledge());
  m.applyAll({place(1, 0, 0), place(2, 1, 0), edge(1, 2), label(1, "shape", "square", 0.9)});
  const AreaId a = m.areas().at(0);
  // Certain labels that disagree at two places are no contradiction (each place has
  // its own shape); at one place they are.
  ASSERT_EQ(m.apply(label(2, "shape", "elongated", 1.0)).kind, UpdateReport::Kind::Evidence);
  ASSERT_EQ(m.apply(label(1, "shape", "elongated", 1.0)).kind, UpdateReport::Kind::Evidence);
  EXPECT_EQ(m.areas(), std::vector<AreaId>{a});
  try {
    m.apply(label(1, "shape", "square", 1.0));
    FAIL() << "contradictory certain labels were accepted";
  } catch (const InconsistentEvidence& e) {
    EXPECT_NE(std::string(e.what()).find("shape(place1)"), std::string::npos) << e.what();
  }
  // The map is not left half-updated: the next update rebuilds, and still refuses.
  EXPECT_THROW(m.apply(label(2, "size", "small", 0.7)), InconsistentEvidence);
}

}  // namespace
}  // namespace loci
