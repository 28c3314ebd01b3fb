// The forest enumeration of the spatial-axiom worlds (scene/spatial_world_enumeration.h)
// against the generic exact solver (ConstrainedEnumeration) on the grounded shipped
// model: the same worlds, log Z, marginals of every On/In/On_t atom and MAP score; and
// every MAP world satisfies the axioms by the independent checker.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/exact/constrained_enumeration.h"
#include "engine/base/error.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"
#include "scene/scene_grounding.h"
#include "scene/spatial_axiom_model.h"
#include "scene/spatial_world_enumeration.h"
#include "sim/synthetic_scenes.h"
#include "tests/scene/spatial_world_fixtures.h"
#include "sim/random_scenes.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci {
namespace {

using namespace spatialtest;

void expectSameAsGeneric(const Scene& s, const std::string& what) {
  const auto perceived = perceiveRelations(s);
  const SceneGrounding grounding(s, perceived, spatialAxiomModel());
  ConstrainedEnumerationParams gp;
  gp.maxNodes = 0;
  ConstrainedEnumeration::Stats stats;
  InferenceResult generic;
  bool feasible = true;
  try {
    generic = ConstrainedEnumeration(gp).run(grounding.graph(), {}, &stats);
  } catch (const InconsistentEvidence&) {
    feasible = false;
  }
  if (!feasible) {
    EXPECT_THROW(SpatialWorldEnumeration::run(bases(s), perceived), InconsistentEvidence) << what;
    return;
  }
  const SpatialWorlds w = SpatialWorldEnumeration::run(bases(s), perceived);
  EXPECT_NEAR(w.logZ, *generic.logZ, 1e-9) << what;
  EXPECT_NEAR(w.mapLogScore, generic.map->logScore, 1e-9) << what;
  if (s.observations.empty()) {
    EXPECT_EQ(w.worlds, stats.solutions) << what;
  }
  for (const GroundedRelation& g : grounding.relations())
    EXPECT_NEAR(w.marginal(g.relation, g.trajector, g.landmark), generic.marginals[g.var][1], 1e-9)
        << what << " " << relationName(g.relation) << "(" << s.objects[g.trajector].id << ", "
        << s.objects[g.landmark].id << ")";
  const auto violations = testing::checkSpatialAxioms(toWorld(s, w.map));
  EXPECT_TRUE(violations.empty()) << what << ": " << (violations.empty() ? "" : violations.front().describe());
  // The MAP world's weight is the reported score: its atoms read back through the grounding.
  const auto a = grounding.assignment(w.map);
  double score = 0.0;
  for (const GroundedRelation& g : grounding.relations())
    if (g.perceived) score += std::log(a[g.var] ? *g.perceived : 1.0 - *g.perceived);
  EXPECT_NEAR(score, w.mapLogScore, 1e-9) << what;
}

TEST(SpatialWorldEnumeration, CountsTheWorldsOfTheGroundedAxioms) {
  // No perception: every world weighs 1, so Z is the number of worlds.
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{2, 1}, {3, 1}, {3, 2}, {4, 1}, {4, 2}, {4, 3}, {5, 1}}) {
    std::mt19937_64 rng(1);
    const Scene s = testing::randomScene(n, b, 0.0, rng, 0.0, 0.2);
    expectSameAsGeneric(s, "n=" + std::to_string(n) + " b=" + std::to_string(b));
    const SpatialWorlds w = SpatialWorldEnumeration::run(bases(s), {});
    EXPECT_NEAR(std::exp(w.logZ), w.worlds, 1e-6 * w.worlds);
  }
}

TEST(SpatialWorldEnumeration, EqualsTheGenericSolverOnRandomScenes) {
  std::mt19937_64 rng(2026);
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{3, 1}, {3, 2}, {4, 1}, {4, 2}, {5, 1}, {5, 2}}) {
    for (int trial = 0; trial < 4; ++trial) {
      const double certain = trial == 3 ? 0.15 : 0.0;
      const Scene s = testing::randomScene(n, b, trial == 0 ? 1.0 : 0.6, rng, certain, 0.2);
      expectSameAsGeneric(s, "n=" + std::to_string(n) + " b=" + std::to_string(b) + " trial " + std::to_string(trial));
    }
  }
}

TEST(SpatialWorldEnumeration, EqualsTheGenericSolverOnGeometricScenes) {
  // Geometry rules out most pairs exactly, which both solvers exploit.
  for (std::size_t n : {5u, 8u, 10u}) {
    const Scene s = parsePerception(testing::syntheticScene(n));
    expectSameAsGeneric(s, "synthetic scene of " + std::to_string(n));
  }
}

TEST(SpatialWorldEnumeration, PruningStaysWithinTheReportedBound) {
  std::mt19937_64 rng(77);
  std::size_t pruned = 0;
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{4, 1}, {5, 1}, {5, 2}}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Scene s = testing::randomScene(n, b, 1.0, rng, 0.3, 0.2);
      const auto perceived = perceiveRelations(s);
      SpatialWorlds exact;
      try {
        exact = SpatialWorldEnumeration::run(bases(s), perceived);
      } catch (const InconsistentEvidence&) {
        continue;
      }
      SpatialWorldEnumerationParams p;
      p.pruneBelow = 1e-4;
      const SpatialWorlds w = SpatialWorldEnumeration::run(bases(s), perceived, p);
      pruned += w.droppedMass > 0 ? 1 : 0;
      EXPECT_LE(w.nodes, exact.nodes);
      EXPECT_LE(w.logZ, exact.logZ + 1e-12);
      EXPECT_GE(w.logZ, exact.logZ - std::log1p(w.droppedMass) - 1e-12);
      EXPECT_NEAR(w.mapLogScore, exact.mapLogScore, 1e-12);
      for (std::size_t x = 0; x < exact.n; ++x)
        for (std::size_t y = 0; y < exact.n; ++y)
          for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT})
            EXPECT_NEAR(w.marginal(r, x, y), exact.marginal(r, x, y), w.droppedMass + 1e-12);
    }
  }
  EXPECT_GT(pruned, 3u);  // the bound was exercised
}

TEST(SpatialWorldEnumeration, RefusesImpossibleEvidenceAndBadInput) {
  std::mt19937_64 rng(3);
  Scene s = testing::randomScene(3, 1, 0.0, rng, 0.0, 0.2);
  // A on B and A on C, both certain: (12) allows one direct support only.
  s.observations = {Observation{SpatialRelation::On, 0, 1, 1.0}, Observation{SpatialRelation::On, 0, 2, 1.0}};
  EXPECT_THROW(SpatialWorldEnumeration::run(bases(s), perceiveRelations(s)), InconsistentEvidence);
  PerceivedRelation bad;
  bad.relation = SpatialRelation::On;
  bad.trajector = 2;  // a base object
  bad.landmark = 0;
  bad.p = 0.5;
  EXPECT_THROW(SpatialWorldEnumeration::run(bases(s), {bad}), InvalidArgument);
  SpatialWorldEnumerationParams p;
  p.maxNodes = 10;
  EXPECT_THROW(SpatialWorldEnumeration::run(bases(testing::randomScene(5, 1, 0.0, rng, 0.0, 0.2)), {}, p), ModelTooLarge);
}

}  // namespace
}  // namespace loci
