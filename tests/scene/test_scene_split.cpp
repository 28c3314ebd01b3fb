// Scene reasoning by independent components (scene/scene_split.h) against the
// whole-scene reasoner (SceneReasonerParams::byComponents = false) on random and
// geometric scenes it can still do: the same MAP world, log Z, MAP score and every
// marginal (1e-9, exact), the relations the split does not list false with marginal 0
// in the whole answer. A building-scale scene (tables and shelves 3 m apart) against
// each table or shelf reasoned about alone, and its MAP against the world it was built as.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "engine/base/error.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"
#include "sim/building_scenes.h"
#include "sim/synthetic_scenes.h"
#include "tests/scene/spatial_world_fixtures.h"

namespace loci {
namespace {

using Key = std::tuple<SpatialRelation, std::string, std::string>;

std::map<Key, const SceneRelation*> byIds(const SceneReasoning& r) {
  std::map<Key, const SceneRelation*> out;
  for (const SceneRelation& rel : r.relations)
    out[{rel.relation, r.objectIds[rel.trajector], r.objectIds[rel.landmark]}] = &rel;
  return out;
}

SceneReasoning reason(const Scene& s, bool split, SceneMethod m = SceneMethod::Auto,
                      SceneExactSolver solver = SceneExactSolver::WorldForests) {
  SceneReasonerParams p;
  p.method = m;
  p.byComponents = split;
  p.exactSolver = solver;
  return SceneReasoner(p).run(s);
}

// `part`'s relations are `whole`'s (same marginals and MAP values); whole's relations
// that part does not list are false in its MAP with marginal 0 (when `complete`: part
// is the whole scene's answer, so nothing else may be left out).
void expectWithin(const SceneReasoning& part, const SceneReasoning& whole, double tol, const std::string& what) {
  const auto w = byIds(whole);
  for (const auto& [key, rel] : byIds(part)) {
    const auto it = w.find(key);
    ASSERT_NE(it, w.end()) << what << ": " << relationName(std::get<0>(key)) << "(" << std::get<1>(key) << ", "
                           << std::get<2>(key) << ") only in the split answer";
    EXPECT_NEAR(rel->marginal, it->second->marginal, tol) << what << " " << std::get<1>(key) << std::get<2>(key);
    EXPECT_EQ(rel->map, it->second->map) << what << " " << std::get<1>(key) << std::get<2>(key);
    EXPECT_EQ(rel->perceived.has_value(), it->second->perceived.has_value()) << what;
  }
}

void expectSameAnswer(const SceneReasoning& split, const SceneReasoning& whole, const std::string& what) {
  ASSERT_EQ(split.method, "exact") << what;
  ASSERT_EQ(whole.method, "exact") << what;
  ASSERT_TRUE(split.feasible && whole.feasible) << what;
  expectWithin(split, whole, 1e-9, what);
  const auto s = byIds(split);
  for (const auto& [key, rel] : byIds(whole))
    if (!s.count(key)) {
      EXPECT_EQ(rel->marginal, 0.0) << what;
      EXPECT_FALSE(rel->map) << what;
    }
  EXPECT_EQ(split.relations.size() + split.omittedRelations, whole.relations.size()) << what;
  EXPECT_TRUE(split.mapWorld.equals(whole.mapWorld)) << what;
  EXPECT_EQ(split.description, whole.description) << what;
  ASSERT_TRUE(split.logZ && whole.logZ && split.mapLogScore && whole.mapLogScore) << what;
  EXPECT_NEAR(*split.logZ, *whole.logZ, 1e-9) << what;
  EXPECT_NEAR(*split.mapLogScore, *whole.mapLogScore, 1e-9) << what;
  EXPECT_EQ(split.marginalErrorBound, std::optional<double>(0.0)) << what;
}

TEST(SceneSplit, SameAnswerAsTheWholeSceneOnRandomScenes) {
  std::mt19937_64 rng(4711);
  std::size_t splitScenes = 0;
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{5, 1}, {6, 2}, {7, 2}, {7, 3}}) {
    for (int trial = 0; trial < 8; ++trial) {
      // Odd trials with unperceived pairs (no unary: they link their objects).
      const Scene s = spatialtest::scatteredScene(n, b, 0.85, rng, trial % 2 ? 0.8 : 1.0);
      const std::string what = std::to_string(n) + " objects, trial " + std::to_string(trial);
      SceneReasoning whole;
      try {
        whole = reason(s, false, SceneMethod::Exact);
      } catch (const InconsistentEvidence&) {
        EXPECT_THROW(reason(s, true, SceneMethod::Exact), InconsistentEvidence) << what;
        continue;
      }
      // Components by the forests without grounding, and (small scenes: the generic
      // enumeration is slow) grounded.
      const SceneReasoning split = reason(s, true, SceneMethod::Exact);
      splitScenes += split.components > 1 ? 1 : 0;
      expectSameAnswer(split, whole, what);
      if (n > 6) continue;
      const SceneReasoning grounded = reason(s, true, SceneMethod::Exact, SceneExactSolver::GroundModel);
      EXPECT_EQ(grounded.components, split.components) << what;
      expectSameAnswer(grounded, whole, what + " (grounded components)");
    }
  }
  EXPECT_GE(splitScenes, 8u);  // the split was exercised
}

TEST(SceneSplit, SameAnswerAsTheWholeSceneOnGeometricScenes) {
  for (std::size_t n : {8u, 16u, 30u}) {
    const Scene s = parsePerception(testing::syntheticScene(n));
    const std::string what = "synthetic scene of " + std::to_string(n);
    const SceneReasoning split = reason(s, true), whole = reason(s, false);
    EXPECT_GT(split.components, 1u) << what;
    EXPECT_GT(split.omittedRelations, 0u) << what;
    EXPECT_LT(split.variables, whole.variables) << what;
    expectSameAnswer(split, whole, what);
  }
}

TEST(SceneSplit, ClassPriorsGiveTheSameDistribution) {
  std::mt19937_64 rng(77);
  const std::vector<std::string> classes{"book", "box", "table"};
  std::uniform_real_distribution<double> u(0.05, 0.95);
  RelationPriors::Table on, in;
  for (const auto& a : classes)
    for (const auto& c : classes) on[{a, c}] = u(rng), in[{a, c}] = u(rng);
  const RelationPriors priors(on, in, 0.0, 0.0);
  std::size_t splitScenes = 0;
  for (int trial = 0; trial < 12; ++trial) {
    Scene s = spatialtest::scatteredScene(6 + trial % 2, 2, 0.85, rng);
    for (std::size_t i = 0; i < s.objects.size(); ++i) s.objects[i].objectClass = classes[i % classes.size()];
    SceneReasonerParams p;
    p.method = SceneMethod::Exact;
    SceneReasonerParams whole = p;
    whole.byComponents = false;
    SceneReasoning a, b;
    try {
      b = SceneReasoner(whole, priors).run(s);
    } catch (const InconsistentEvidence&) {
      continue;
    }
    a = SceneReasoner(p, priors).run(s);
    const std::string what = "trial " + std::to_string(trial);
    splitScenes += a.components > 1 ? 1 : 0;
    EXPECT_EQ(a.model, "spatial_classes") << what;
    EXPECT_EQ(a.classPriorsUsed, b.classPriorsUsed) << what;
    expectWithin(a, b, 1e-9, what);
    EXPECT_TRUE(a.mapWorld.equals(b.mapWorld)) << what;
    // log Z leaves out the priors' constant factors on omitted pairs; P(MAP) does not.
    ASSERT_TRUE(a.mapLogProbability && b.mapLogProbability) << what;
    EXPECT_NEAR(*a.mapLogProbability, *b.mapLogProbability, 1e-9) << what;
  }
  EXPECT_GT(splitScenes, 2u);
}

// Groups of a building scene: the objects of each table or shelf (3 m apart, so x
// and y rounded to 3 m name it), as their own perception JSON.
std::vector<Scene> furnitureUnits(const nlohmann::json& perception) {
  std::map<std::pair<long, long>, nlohmann::json> units;
  std::map<std::string, std::pair<long, long>> unitOf;
  for (const auto& o : perception["objects"]) {
    const auto& at = o["pose"]["position"];
    const std::pair<long, long> u{std::lround(at[0].get<double>() / 3.0), std::lround(at[1].get<double>() / 3.0)};
    units[u]["objects"].push_back(o);
    unitOf[o["id"].get<std::string>()] = u;
  }
  for (const auto& obs : perception["observations"]) units[unitOf.at(obs["args"][0])]["observations"].push_back(obs);
  std::vector<Scene> out;
  for (auto& [u, j] : units) out.push_back(parsePerception(j));
  return out;
}

TEST(SceneSplit, BuildingSceneEqualsEachTableReasonedAlone) {
  const auto built = testing::buildingScene(320);
  const Scene scene = parsePerception(built.perception);
  const SceneReasoning all = reason(scene, true);
  ASSERT_EQ(all.method, "exact");
  ASSERT_TRUE(all.feasible);
  EXPECT_GT(all.components, 50u);
  const std::vector<Scene> units = furnitureUnits(built.perception);
  ASSERT_GT(units.size(), 10u);
  double logZ = 0.0;
  std::size_t listed = 0;
  for (const Scene& unit : units) {
    const SceneReasoning alone = reason(unit, false);  // the whole-scene reasoner on one table
    const std::string what = "unit of " + unit.objects.front().id;
    ASSERT_EQ(alone.method, "exact") << what;
    ASSERT_TRUE(alone.logZ) << what;
    logZ += *alone.logZ;
    // Everything the building answer lists about this unit is the unit's answer.
    const auto mine = byIds(alone);
    for (const auto& [key, rel] : byIds(all)) {
      const auto it = mine.find(key);
      if (it == mine.end()) continue;
      ++listed;
      EXPECT_NEAR(rel->marginal, it->second->marginal, 1e-9) << what;
      EXPECT_EQ(rel->map, it->second->map) << what;
    }
    // What it leaves out is false in the unit's answer.
    const auto every = byIds(all);
    for (const auto& [key, rel] : mine)
      if (!every.count(key)) {
        EXPECT_EQ(rel->marginal, 0.0) << what;
        EXPECT_FALSE(rel->map) << what;
      }
  }
  EXPECT_EQ(listed, all.relations.size());  // no relation between two units is listed
  EXPECT_NEAR(*all.logZ, logZ, 1e-9);
  // The MAP is the world the scene was built as.
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) index[scene.objects[i].id] = i;
  for (std::size_t k = 0; k < built.ids.size(); ++k) {
    const std::size_t x = index.at(built.ids[k]);
    if (scene.objects[x].base) continue;
    for (std::size_t y = 0; y < scene.objects.size(); ++y) {
      if (y == x) continue;
      EXPECT_EQ(all.mapWorld.get(SpatialRelation::On, x, y), scene.objects[y].id == built.support[k]) << built.ids[k];
      EXPECT_EQ(all.mapWorld.get(SpatialRelation::In, x, y), scene.objects[y].id == built.container[k])
          << built.ids[k];
    }
  }
}

TEST(SceneSplit, ForcedApproximateSolvesEachComponentApproximately) {
  const auto built = testing::buildingScene(30);
  const Scene scene = parsePerception(built.perception);
  const SceneReasoning exact = reason(scene, true), approx = reason(scene, true, SceneMethod::Approximate);
  ASSERT_EQ(approx.method, "approximate");
  ASSERT_TRUE(approx.feasible);
  EXPECT_EQ(approx.components, exact.components);
  EXPECT_GT(approx.components, 1u);
  EXPECT_TRUE(approx.mapWorld.equals(exact.mapWorld));  // peaked perception: the same MAP
  // Grounded components list their zero pairs too; what both list agrees closely.
  expectWithin(exact, approx, 0.05, "approximate");
}

TEST(SceneSplit, ObjectThatCanRestOnNothingIsAContradiction) {
  nlohmann::json j = testing::syntheticScene(8);
  j["objects"][1]["pose"]["position"] = {40.0, 40.0, 5.0};  // far from everything
  const Scene s = parsePerception(j);
  ASSERT_FALSE(s.objects[1].base);
  EXPECT_THROW(reason(s, true), InconsistentEvidence);
  EXPECT_THROW(reason(s, false), InconsistentEvidence);
}

TEST(SceneSplit, SparseEntriesNamingNoPairAreRefused) {
  const Scene s = parsePerception(testing::syntheticScene(5));
  std::size_t base = 0;
  while (!s.objects[base].base) ++base;
  const SceneReasoner r;
  EXPECT_THROW(r.runSparse(s, {PerceivedRelation{SpatialRelation::On, base, 0, 0.5, PerceptionSource::Observation}}),
               InvalidArgument);
  EXPECT_THROW(r.runSparse(s, {PerceivedRelation{SpatialRelation::On, 0, 99, 0.5, PerceptionSource::Observation}}),
               InvalidArgument);
  EXPECT_THROW(r.runSparse(s, {PerceivedRelation{SpatialRelation::On, 0, 0, 0.5, PerceptionSource::Observation}}),
               InvalidArgument);
}

TEST(SceneSplit, DenseAndSparseCallsAgree) {
  const Scene s = parsePerception(testing::syntheticScene(12));
  const SceneReasoner r;
  const SceneReasoning a = r.run(s), b = r.run(s, perceiveRelations(s)), c = r.runSparse(s, perceiveSparse(s));
  EXPECT_GT(a.components, 1u);
  for (const SceneReasoning* x : {&b, &c}) {
    EXPECT_EQ(x->components, a.components);
    EXPECT_TRUE(x->mapWorld.equals(a.mapWorld));
    expectWithin(*x, a, 1e-12, "dense/sparse");
  }
  // A partial dense list (its unlisted pairs unperceived) is grounded whole.
  std::vector<PerceivedRelation> partial = perceiveRelations(s);
  partial.pop_back();
  EXPECT_EQ(r.run(s, partial).components, 1u);
}

}  // namespace
}  // namespace loci
