// Enumeration by independent components (scene/spatial_components.h) against the
// whole-problem enumeration: the same log Z, every On/In/On_t marginal and MAP, on
// random and geometric scenes; and, past 64 objects, many independent random scenes
// side by side against each one enumerated alone.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "engine/base/error.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"
#include "scene/spatial_components.h"
#include "scene/spatial_world_enumeration.h"
#include "sim/random_scenes.h"
#include "sim/synthetic_scenes.h"
#include "tests/scene/spatial_world_fixtures.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci {
namespace {

using namespace spatialtest;
constexpr SpatialRelation kRelations[] = {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT};

SpatialWorlds sparse(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived, bool split) {
  SpatialWorldEnumerationParams p;
  p.unlisted = UnlistedPairs::Zero;
  p.byComponents = split;
  return SpatialWorldEnumeration::run(base, perceived, p);
}

// a's objects are b's at index map[i].
void expectSame(const SpatialWorlds& a, const SpatialWorlds& b, const std::vector<std::size_t>& map,
                const std::string& what) {
  for (std::size_t x = 0; x < map.size(); ++x)
    for (std::size_t y = 0; y < map.size(); ++y)
      for (SpatialRelation r : kRelations)
        EXPECT_NEAR(a.marginal(r, map[x], map[y]), b.marginal(r, x, y), 1e-10)
            << what << ": " << relationName(r) << "(" << x << "," << y << ")";
  for (std::size_t x = 0; x < map.size(); ++x)
    for (std::size_t y = 0; y < map.size(); ++y)
      for (SpatialRelation r : kRelations)
        EXPECT_EQ(a.map.get(r, map[x], map[y]), b.map.get(r, x, y)) << what << ": MAP " << relationName(r);
}

std::vector<std::size_t> identity(std::size_t n) {
  std::vector<std::size_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = i;
  return v;
}

TEST(SpatialComponents, SameAsTheWholeEnumerationOnRandomScenes) {
  std::mt19937_64 rng(5150);
  std::size_t split = 0;
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{5, 1}, {6, 1}, {6, 2}, {7, 2}}) {
    for (int trial = 0; trial < 6; ++trial) {
      // Mostly certain zeros between non-base objects, so that the scene falls apart;
      // every other pair observed (continuous values: no ties for the MAP).
      const Scene s = scatteredScene(n, b, 0.85, rng);
      const auto perceived = perceiveRelations(s);
      SpatialWorlds whole;
      try {
        whole = SpatialWorldEnumeration::run(bases(s), perceived);
      } catch (const InconsistentEvidence&) {
        EXPECT_THROW(sparse(bases(s), perceived, true), InconsistentEvidence);
        continue;
      }
      const SpatialWorlds parts = sparse(bases(s), perceived, true);
      split += spatialComponents(bases(s), perceived).size() > 1 ? 1 : 0;
      const std::string what = std::to_string(n) + " objects, trial " + std::to_string(trial);
      EXPECT_NEAR(parts.logZ, whole.logZ, 1e-10) << what;
      EXPECT_NEAR(parts.mapLogScore, whole.mapLogScore, 1e-10) << what;
      EXPECT_DOUBLE_EQ(parts.worlds, whole.worlds) << what;
      expectSame(parts, whole, identity(n), what);
      const auto violations = testing::checkSpatialAxioms(toWorld(s, parts.map));
      EXPECT_TRUE(violations.empty()) << what;
    }
  }
  EXPECT_GT(split, 5u);  // the split was exercised
}

TEST(SpatialComponents, SparsePerceptionOfGeometricScenesGivesTheDenseAnswer) {
  for (std::size_t n : {5u, 8u, 10u, 16u}) {
    const Scene s = parsePerception(testing::syntheticScene(n));
    const SpatialWorlds whole = SpatialWorldEnumeration::run(bases(s), perceiveRelations(s));
    const auto sp = perceiveSparse(s);
    const std::string what = "synthetic scene of " + std::to_string(n);
    EXPECT_GT(spatialComponents(bases(s), sp).size(), 1u) << what;
    for (bool split : {false, true}) {
      const SpatialWorlds parts = sparse(bases(s), sp, split);
      EXPECT_NEAR(parts.logZ, whole.logZ, 1e-10) << what;
      EXPECT_NEAR(parts.mapLogScore, whole.mapLogScore, 1e-10) << what;
      expectSame(parts, whole, identity(n), what);
    }
  }
}

// Independent random scenes of m non-base objects side by side, sharing b base objects
// (the last ones): past 64 objects, each copy must come out as when it is alone.
TEST(SpatialComponents, NoObjectCapIndependentScenesSideBySide) {
  std::mt19937_64 rng(99);
  const std::size_t copies = 24, m = 4, b = 2, n = copies * m + b;
  std::vector<bool> base(n, false);
  for (std::size_t i = copies * m; i < n; ++i) base[i] = true;
  std::vector<PerceivedRelation> all;
  std::vector<SpatialWorlds> alone;
  std::vector<std::vector<std::size_t>> maps;
  double logZ = 0.0, mapScore = 0.0;
  while (alone.size() < copies) {
    const Scene s = testing::randomScene(m + b, b, 1.0, rng, 0.5);
    try {
      alone.push_back(SpatialWorldEnumeration::run(bases(s), perceiveRelations(s)));
    } catch (const InconsistentEvidence&) {
      continue;
    }
    const std::size_t c = maps.size();
    std::vector<std::size_t> map;
    for (std::size_t i = 0; i < m + b; ++i) map.push_back(i < m ? c * m + i : copies * m + (i - m));
    for (PerceivedRelation r : perceiveRelations(s)) {
      r.trajector = map[r.trajector], r.landmark = map[r.landmark];
      all.push_back(r);
    }
    maps.push_back(map);
    logZ += alone.back().logZ;
    mapScore += alone.back().mapLogScore;
  }
  const SpatialWorlds big = sparse(base, all, true);
  EXPECT_EQ(big.n, n);
  EXPECT_NEAR(big.logZ, logZ, 1e-9);
  EXPECT_NEAR(big.mapLogScore, mapScore, 1e-9);
  for (std::size_t c = 0; c < copies; ++c) expectSame(big, alone[c], maps[c], "copy " + std::to_string(c));
  // Nothing relates two copies.
  for (SpatialRelation r : kRelations) EXPECT_EQ(big.marginal(r, 0, m), 0.0);
}

TEST(SpatialComponents, BadEntriesAreReportedAsWithoutTheSplit) {
  std::vector<bool> base{false, false, true};
  PerceivedRelation onBase{SpatialRelation::On, 2, 0, 0.5, PerceptionSource::Observation};
  EXPECT_THROW(sparse(base, {onBase}, true), InvalidArgument);
  PerceivedRelation outside{SpatialRelation::On, 0, 7, 0.5, PerceptionSource::Observation};
  EXPECT_THROW(sparse(base, {outside}, true), InvalidArgument);
  // An object that can rest on nothing: no world.
  PerceivedRelation only{SpatialRelation::On, 0, 2, 0.5, PerceptionSource::Observation};
  EXPECT_THROW(sparse(base, {only}, true), InconsistentEvidence);
}

}  // namespace
}  // namespace loci
