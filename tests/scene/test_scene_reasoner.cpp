// Scene reasoning: every MAP satisfies the twelve axioms (checked by the independent
// evaluator tests/support/spatial_axioms_checker.h); on small random scenes the exact
// MAP and marginals equal a direct enumeration written here, and BruteForce on the
// ground model; approximate and exact agree on small scenes within a stated bound.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/graph/arc_consistency.h"
#include "engine/exact/brute_force.h"
#include "engine/exact/constrained_enumeration.h"
#include "engine/base/error.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"
#include "scene/spatial_axiom_model.h"
#include "tests/scene/spatial_world_fixtures.h"
#include "sim/random_scenes.h"
#include "tests/support/spatial_axioms_checker.h"
#include "sim/synthetic_scenes.h"

namespace loci {
namespace {

using testing::AxiomWorld;

using testing::randomScene;

using spatialtest::toWorld;

void expectAxioms(const Scene& s, const SceneReasoning& r, const std::string& what) {
  ASSERT_TRUE(r.feasible) << what;
  const auto violations = testing::checkSpatialAxioms(toWorld(s, r.mapWorld));
  EXPECT_TRUE(violations.empty()) << what << ": " << (violations.empty() ? "" : violations.front().describe());
  // The relation table agrees with the MAP world.
  for (const SceneRelation& rel : r.relations)
    EXPECT_EQ(rel.map, r.mapWorld.get(rel.relation, rel.trajector, rel.landmark)) << what;
}

SceneReasoning reason(const Scene& s, SceneMethod m) {
  SceneReasonerParams p;
  p.method = m;
  return SceneReasoner(p).run(s);
}

// ---- direct enumeration, independent of the grounding -----------------------------
//
// Worlds are truth assignments of On, In, On_t over the pairs (x, y), x != y, x not base
// (the other atoms are false by the conventions). A world's weight is the product over
// perceived relations of p (true) or 1 - p (false), if it satisfies the axioms
// (checker), else 0. This equals the ground model's distribution over On/In/On_t:
// the model's factors are the hard axioms, the unaries [1-p, p], and auxiliary
// variables that are each a deterministic function of the relation variables (their
// only factors are hard equivalences, dsl/ground/formula_compiler.h), so summing them out
// leaves exactly one completion of weight 1 per feasible world.
//
// When the full space is too large, On and In are enumerated and On_t is taken as the
// closure of On under (6) and (9) (On_t(x,z) <- On_t(x,y) & On_t(y,z), In(x,y) &
// On_t(y,z)). Why nothing is lost: (5), (6), (9) force On_t to contain that closure;
// (10) makes every On_t(x,y) follow from On(x,y) or from an On/In step x -> z with
// On_t(z,y), and such justifications cannot cycle because On_t u In is a strict partial
// order ((3)-(9)), so On_t is exactly the closure. ClosureEqualsFullEnumeration checks
// this on the sizes where the full space is enumerable.
struct Enumeration {
  double z = 0;
  std::vector<std::vector<std::vector<double>>> pTrue;  // [relation][x][y], relation 0 On, 1 In, 2 On_t
  double bestWeight = 0;
  std::size_t feasibleWorlds = 0;
};

struct Pair {
  std::size_t x, y;
};

std::vector<Pair> pairsOf(const Scene& s) {
  std::vector<Pair> out;
  for (std::size_t x = 0; x < s.objects.size(); ++x)
    for (std::size_t y = 0; y < s.objects.size(); ++y)
      if (x != y && !s.objects[x].base) out.push_back({x, y});
  return out;
}

double perceivedOf(const Scene& s, SpatialRelation r, std::size_t x, std::size_t y) {
  const Observation* o = s.observation(r, x, y);
  return o ? o->p : -1.0;
}

void accumulate(const Scene& s, const AxiomWorld& w, Enumeration& e) {
  if (!testing::satisfiesSpatialAxioms(w)) return;
  double weight = 1.0;
  for (const Pair& p : pairsOf(s)) {
    const double pOn = perceivedOf(s, SpatialRelation::On, p.x, p.y);
    const double pIn = perceivedOf(s, SpatialRelation::In, p.x, p.y);
    if (pOn >= 0) weight *= w.on[p.x][p.y] ? pOn : 1 - pOn;
    if (pIn >= 0) weight *= w.in[p.x][p.y] ? pIn : 1 - pIn;
  }
  ++e.feasibleWorlds;
  e.z += weight;
  e.bestWeight = std::max(e.bestWeight, weight);
  for (const Pair& p : pairsOf(s)) {
    if (w.on[p.x][p.y]) e.pTrue[0][p.x][p.y] += weight;
    if (w.in[p.x][p.y]) e.pTrue[1][p.x][p.y] += weight;
    if (w.ont[p.x][p.y]) e.pTrue[2][p.x][p.y] += weight;
  }
}

Enumeration enumerate(const Scene& s, bool closure) {
  const std::size_t n = s.objects.size();
  const auto pairs = pairsOf(s);
  const std::size_t k = pairs.size();
  Enumeration e;
  e.pTrue.assign(3, std::vector<std::vector<double>>(n, std::vector<double>(n, 0.0)));
  const std::size_t bits = closure ? 2 * k : 3 * k;
  for (std::size_t m = 0; m < (std::size_t{1} << bits); ++m) {
    AxiomWorld w(n);
    for (std::size_t i = 0; i < n; ++i) w.base[i] = s.objects[i].base;
    for (std::size_t i = 0; i < k; ++i) {
      w.on[pairs[i].x][pairs[i].y] = (m >> i) & 1;
      w.in[pairs[i].x][pairs[i].y] = (m >> (k + i)) & 1;
      if (!closure) w.ont[pairs[i].x][pairs[i].y] = (m >> (2 * k + i)) & 1;
    }
    if (closure) {
      w.ont = w.on;
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t x = 0; x < n; ++x)
          for (std::size_t y = 0; y < n; ++y)
            for (std::size_t z = 0; z < n; ++z)
              if (!w.ont[x][z] && ((w.ont[x][y] || w.in[x][y]) && w.ont[y][z])) w.ont[x][z] = changed = true;
      }
    }
    accumulate(s, w, e);
  }
  for (auto& rel : e.pTrue)
    for (auto& row : rel)
      for (double& v : row) v /= e.z;
  return e;
}

void expectEqualsEnumeration(const Scene& s, const SceneReasoning& r, const Enumeration& e, const std::string& what) {
  ASSERT_EQ(r.method, "exact") << what;
  expectAxioms(s, r, what);
  for (const SceneRelation& rel : r.relations) {
    const std::size_t ri = rel.relation == SpatialRelation::On ? 0 : rel.relation == SpatialRelation::In ? 1 : 2;
    EXPECT_NEAR(rel.marginal, e.pTrue[ri][rel.trajector][rel.landmark], 1e-9)
        << what << " " << relationName(rel.relation) << "(" << rel.trajector << "," << rel.landmark << ")";
  }
  ASSERT_TRUE(r.mapLogProbability.has_value());
  EXPECT_NEAR(*r.mapLogProbability, std::log(e.bestWeight / e.z), 1e-9) << what;
}

TEST(SceneReasoner, ClosureEqualsFullEnumeration) {
  // The On_t-as-closure shortcut of the test enumeration against the full space.
  std::mt19937_64 rng(11);
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{3, 1}, {3, 2}, {4, 2}}) {
    const Scene s = randomScene(n, b, 0.8, rng);
    const Enumeration full = enumerate(s, false), closed = enumerate(s, true);
    EXPECT_EQ(full.feasibleWorlds, closed.feasibleWorlds);
    EXPECT_NEAR(full.z, closed.z, 1e-12);
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t x = 0; x < n; ++x)
        for (std::size_t y = 0; y < n; ++y) EXPECT_NEAR(full.pTrue[r][x][y], closed.pTrue[r][x][y], 1e-12);
  }
}

TEST(SceneReasoner, ExactEqualsDirectEnumerationOnRandomScenes) {
  std::mt19937_64 rng(2024);
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{3, 1}, {3, 2}, {4, 1}, {4, 2}}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Scene s = randomScene(n, b, trial == 0 ? 1.0 : 0.7, rng);
      const std::string what = "n=" + std::to_string(n) + " b=" + std::to_string(b) + " trial " + std::to_string(trial);
      const Enumeration e = enumerate(s, /*closure=*/3 * pairsOf(s).size() > 18);
      expectEqualsEnumeration(s, reason(s, SceneMethod::Auto), e, what);
      expectEqualsEnumeration(s, reason(s, SceneMethod::Exact), e, what + " (forced exact)");
    }
  }
}

TEST(SceneReasoner, EveryExactSolverMatchesBruteForceOnTheGroundModel) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 4; ++trial) {
    const Scene s = randomScene(3, 1 + trial % 2, 0.8, rng);
    const SceneGrounding grounding(s, perceiveRelations(s), spatialAxiomModel());
    if (grounding.graph().numVariables() > 22) continue;  // brute force only when tiny
    const InferenceResult bf = BruteForce().run(grounding.graph());
    // Force each exact solver: the forests, then on the ground model the junction tree
    // and the constrained enumeration (through the limits of the rule).
    for (const std::string solver : {"forest-enumeration", "junction-tree", "constrained-enumeration"}) {
      SceneReasonerParams p;
      p.method = SceneMethod::Exact;
      p.exactSolver = solver == "forest-enumeration" ? SceneExactSolver::WorldForests : SceneExactSolver::GroundModel;
      p.jtMaxCliqueEntries = solver == "junction-tree" ? 1e18 : 0.0;
      const SceneReasoning r = SceneReasoner(p).infer(s, grounding);
      EXPECT_EQ(r.solver, solver);
      for (const SceneRelation& rel : r.relations) {
        VarId v = 0;
        for (const GroundedRelation& g : grounding.relations())
          if (g.relation == rel.relation && g.trajector == rel.trajector && g.landmark == rel.landmark) v = g.var;
        EXPECT_NEAR(rel.marginal, bf.marginals[v][1], 1e-9);
      }
      EXPECT_NEAR(*r.logZ, *bf.logZ, 1e-9);
      EXPECT_NEAR(*r.mapLogProbability, *bf.map->logProbability, 1e-9);
    }
  }
}

TEST(SceneReasoner, ExactUpToFiveNonBaseObjects) {
  // The automatic rule stays exact at five non-base objects: the shipped desk scene
  // and a synthetic one (geometry). (Uninformative random values at this size take
  // 1e8-3e8 search nodes: the benchmark's territory, not a unit test's.)
  std::vector<Scene> scenes{loadPerceptionFile(std::string(LOCI_SOURCE_DIR) + "/examples/scenes/desk.json"),
                            parsePerception(testing::syntheticScene(6))};
  for (const Scene& s : scenes) {
    std::size_t nonBase = 0;
    for (const auto& o : s.objects) nonBase += o.base ? 0 : 1;
    ASSERT_EQ(nonBase, 5u);
    const SceneReasoning r = reason(s, SceneMethod::Auto);
    EXPECT_EQ(r.method, "exact") << r.reason;
    expectAxioms(s, r, "5 non-base");
    // Exact marginals respect the axioms: On(x,y) -> On_t(x,y) gives P(On) <= P(On_t).
    for (const SceneRelation& on : r.relations)
      if (on.relation == SpatialRelation::On)
        for (const SceneRelation& ont : r.relations)
          if (ont.relation == SpatialRelation::OnT && ont.trajector == on.trajector && ont.landmark == on.landmark) {
            EXPECT_LE(on.marginal, ont.marginal + 1e-12);
          }
  }
}

TEST(SceneReasoner, MapSatisfiesTheAxiomsOnRandomScenes) {
  std::mt19937_64 rng(99);
  for (std::size_t n = 3; n <= 12; ++n) {
    const std::size_t b = 1 + n % 3 / 2;
    const Scene s = randomScene(n, b, 0.6, rng, n >= 7 ? 0.7 : 0.0);
    const std::string what = "n=" + std::to_string(n);
    const SceneReasoning approx = reason(s, SceneMethod::Approximate);
    EXPECT_EQ(approx.method, "approximate");
    expectAxioms(s, approx, what + " approximate");
    if (n - b <= 5) expectAxioms(s, reason(s, SceneMethod::Auto), what + " auto");
  }
}

TEST(SceneReasoner, MapSatisfiesTheAxiomsOnSyntheticGeometricScenes) {
  for (std::size_t n : {3, 6, 12}) {
    const Scene s = parsePerception(testing::syntheticScene(n));
    expectAxioms(s, reason(s, SceneMethod::Auto), "synthetic " + std::to_string(n));
    expectAxioms(s, reason(s, SceneMethod::Approximate), "synthetic approximate " + std::to_string(n));
  }
}

TEST(SceneReasoner, MapSatisfiesTheAxiomsOnShippedExamples) {
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/scenes";
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const Scene s = loadPerceptionFile(entry.path().string());
    for (SceneMethod m : {SceneMethod::Auto, SceneMethod::Approximate})
      expectAxioms(s, reason(s, m), entry.path().filename().string() + " " + toString(m));
  }
  EXPECT_GE(files, 7u);
}

TEST(SceneReasoner, TheBookIsInTheBoxOnTheTable) {
  const Scene s = loadPerceptionFile(std::string(LOCI_SOURCE_DIR) + "/examples/scenes/book_in_box_on_table.json");
  const SceneReasoning r = reason(s, SceneMethod::Auto);
  EXPECT_EQ(r.method, "exact");
  EXPECT_EQ(r.description, (std::vector<std::string>{"book in box", "box on table"}));
}

// Approximate against exact on small scenes. The MAP of the approximate path is never
// better than the exact one and equal in at least half of these scenes (7-8 of 12
// measured; local search has a time limit, so the count can vary with machine load). BP marginals on the loopy axiom graph are far from exact: the stated bound
// is a mean absolute error of at most 0.45 per scene (up to 0.40 measured on these
// seeds; the hard transitivity/hierarchy loops make BP overconfident).
TEST(SceneReasoner, ApproximateAgreesWithExactOnSmallScenes) {
  std::mt19937_64 rng(31);
  int equalMaps = 0, scenes = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::size_t n = 3 + trial % 3, b = 1 + trial % 2;
    const Scene s = randomScene(n, b, 0.9, rng);
    const SceneReasoning ex = reason(s, SceneMethod::Exact), ap = reason(s, SceneMethod::Approximate);
    ASSERT_TRUE(ex.feasible && ap.feasible);
    ++scenes;
    EXPECT_LE(*ap.mapLogScore, *ex.mapLogScore + 1e-9);
    if (std::abs(*ap.mapLogScore - *ex.mapLogScore) < 1e-9) ++equalMaps;
    double err = 0;
    for (std::size_t i = 0; i < ex.relations.size(); ++i) err += std::abs(ex.relations[i].marginal - ap.relations[i].marginal);
    EXPECT_LE(err / static_cast<double>(ex.relations.size()), 0.45) << "trial " << trial;
  }
  EXPECT_GE(2 * equalMaps, scenes) << equalMaps << " of " << scenes;
}

// SceneGrounding::assignment completes the auxiliaries: a world satisfying the axioms
// (checked by the independent evaluator), here a tower on the first base object, gets
// an assignment of nonzero probability when no perceived value is certain; changing
// one auxiliary makes it impossible (each is determined).
TEST(SceneReasoner, AssignmentOfAnAxiomWorldHasNonzeroProbability) {
  std::mt19937_64 rng(5);
  for (std::size_t n : {4, 6, 8}) {
    const Scene s = randomScene(n, 2, 0.7, rng);
    const SceneGrounding grounding(s, perceiveRelations(s), spatialAxiomModel());
    RelationValues w(n);
    const std::size_t base = n - 2;
    for (std::size_t x = 0; x < base; ++x) {  // x on x + 1, the top of the tower on the base
      const std::size_t below = x + 1 < base ? x + 1 : base;
      w.set(SpatialRelation::On, x, below);
      for (std::size_t y = x + 1; y < base; ++y) w.set(SpatialRelation::OnT, x, y);
      w.set(SpatialRelation::OnT, x, base);
    }
    ASSERT_TRUE(testing::satisfiesSpatialAxioms(toWorld(s, w))) << n;
    auto a = grounding.assignment(w);
    EXPECT_GT(grounding.graph().logScore(a), -std::numeric_limits<double>::infinity()) << n;
    std::size_t aux = 0;
    for (VarId v = 0; v < a.size(); ++v)
      if (grounding.ground().auxiliary[v]) {
        ++aux;
        a[v] = 1 - a[v];
        EXPECT_EQ(grounding.graph().logScore(a), -std::numeric_limits<double>::infinity()) << n << " aux " << v;
        a[v] = 1 - a[v];
      }
    if (n == 8) {
      EXPECT_GT(aux, 0u);
    }
  }
}

// Beyond the exact limit, Auto runs arc consistency and then exact inference on the
// variables it leaves free when they are few: on seeded scenes of 7-9 objects with
// many certain zeros (as geometry gives), its marginals, log Z and MAP score equal
// the constrained enumeration of the whole grounding conditioned on the forced states
// with condition() (every variable kept, delta unaries), i.e. without the clamping
// (ArcConsistency and ClampedGraph have their own tests against brute force).
TEST(SceneReasoner, AutoIsExactOnWhatArcConsistencyLeavesFree) {
  std::mt19937_64 rng(17);
  int compared = 0;
  for (std::size_t n : {7, 8, 9}) {
    for (int trial = 0; trial < 3; ++trial) {
      Scene s = randomScene(n, 1, 0.6, rng, 0.85);  // 6-8 non-base objects
      // Every object may rest on the base (no certain zero there): a feasible world.
      std::erase_if(s.observations, [&](const Observation& o) {
        return o.relation == SpatialRelation::On && s.objects[o.landmark].base && o.p == 0.0;
      });
      const std::string what = "n=" + std::to_string(n) + " trial " + std::to_string(trial);
      // Without the forest enumeration, which Auto tries first (and which must agree).
      SceneReasonerParams noForests;
      noForests.largeSceneWorldMaxNodes = 0;
      const SceneReasoning a = SceneReasoner(noForests).run(s);
      if (a.method != "exact") continue;  // the residual was too large: approximate
      EXPECT_NE(a.solver.find("arc-consistency"), std::string::npos) << what;
      expectAxioms(s, a, what);
      const SceneReasoning f = reason(s, SceneMethod::Auto);
      EXPECT_EQ(f.solver, "forest-enumeration") << what;
      EXPECT_NEAR(*f.logZ, *a.logZ, 1e-9) << what;
      for (std::size_t i = 0; i < a.relations.size(); ++i)
        EXPECT_NEAR(f.relations[i].marginal, a.relations[i].marginal, 1e-9) << what;
      const SceneGrounding grounding(s, perceiveRelations(s), spatialAxiomModel());
      const auto forced = ArcConsistency::forcedStates(grounding.graph());
      ASSERT_TRUE(forced.has_value());
      ConstrainedEnumerationParams ep;
      ep.maxNodes = 5e7;
      const InferenceResult e = ConstrainedEnumeration(ep).run(condition(grounding.graph(), *forced));
      ++compared;
      for (const SceneRelation& rel : a.relations) {
        VarId v = 0;
        for (const GroundedRelation& g : grounding.relations())
          if (g.relation == rel.relation && g.trajector == rel.trajector && g.landmark == rel.landmark) v = g.var;
        EXPECT_NEAR(rel.marginal, e.marginals[v][1], 1e-9) << what;
      }
      EXPECT_NEAR(*a.logZ, *e.logZ, 1e-9) << what;
      EXPECT_NEAR(*a.mapLogScore, e.map->logScore, 1e-9) << what;
    }
  }
  EXPECT_GE(compared, 3);
}

// Approximate marginals on seeded random scenes of 4 and 5 objects (every On/In pair
// perceived with probability 0.9): Blend (the default: worlds one trajector away from
// the MAP counted exactly, BP for the Bethe mass beyond) against exact. Stated bounds:
// the mean over scenes of the per-scene mean |error| is at most 0.17 (0.145 measured;
// BP alone 0.149), and at most
// Bethe's (BP alone) on the same scenes. MapNeighbourhood marginals come from worlds
// that satisfy the axioms, so they respect (5): P(On(x,y)) <= P(On_t(x,y)).
TEST(SceneReasoner, ApproximateMarginalsAreWithinTheirStatedBounds) {
  // Forced approximate on seeded random scenes, against exact: Blend within 0.17 and
  // no worse than BP (Bethe) alone; the default, Sampling, within 0.01 (measured 0.0035;
  // BP ~0.15, bench_scene_accuracy).
  std::mt19937_64 rng(4242);
  double blendSum = 0, betheSum = 0, gibbsSum = 0;
  int scenes = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const std::size_t n = 4 + trial % 2, b = 1 + (trial / 2) % 2;
    const Scene s = randomScene(n, b, 0.9, rng);
    SceneReasonerParams p;
    p.method = SceneMethod::Approximate;
    p.sampler.maxSeconds = 1e9;  // the same work whatever the load
    const SceneReasoning ex = reason(s, SceneMethod::Exact), gibbs = SceneReasoner(p).run(s);
    EXPECT_NE(gibbs.solver.find("forest-sampling"), std::string::npos) << gibbs.solver;
    expectAxioms(s, gibbs, "sampling, trial " + std::to_string(trial));
    p.approximateMarginals = ApproximateMarginals::Blend;
    const SceneReasoning blend = SceneReasoner(p).run(s);
    p.approximateMarginals = ApproximateMarginals::Bethe;
    const SceneReasoning bethe = SceneReasoner(p).run(s);
    p.approximateMarginals = ApproximateMarginals::MapNeighbourhood;
    const SceneReasoning nb = SceneReasoner(p).run(s);
    double eb = 0, et = 0, eg = 0;
    for (std::size_t i = 0; i < ex.relations.size(); ++i) {
      eb += std::abs(blend.relations[i].marginal - ex.relations[i].marginal);
      et += std::abs(bethe.relations[i].marginal - ex.relations[i].marginal);
      eg += std::abs(gibbs.relations[i].marginal - ex.relations[i].marginal);
    }
    blendSum += eb / static_cast<double>(ex.relations.size());
    betheSum += et / static_cast<double>(ex.relations.size());
    gibbsSum += eg / static_cast<double>(ex.relations.size());
    ++scenes;
    for (std::size_t i = 0; i + 2 < nb.relations.size(); i += 3) {  // On, In, On_t of one pair
      ASSERT_EQ(nb.relations[i].relation, SpatialRelation::On);
      ASSERT_EQ(nb.relations[i + 2].relation, SpatialRelation::OnT);
      EXPECT_LE(nb.relations[i].marginal, nb.relations[i + 2].marginal + 1e-12) << "trial " << trial;
    }
  }
  const double blendMean = blendSum / scenes, betheMean = betheSum / scenes, gibbsMean = gibbsSum / scenes;
  std::printf("mean |error|: sampling %.4f, blend %.4f, bethe %.4f over %d scenes\n", gibbsMean, blendMean, betheMean,
              scenes);
  EXPECT_LE(gibbsMean, 0.01);
  EXPECT_LE(blendMean, 0.17);
  EXPECT_LE(blendMean, betheMean + 1e-12);
}

TEST(SceneReasoner, RejectsASceneWithoutBaseObjects) {
  Scene s;
  s.objects.push_back(SceneObject{"A", "", false, std::nullopt, std::nullopt});
  s.objects.push_back(SceneObject{"B", "", false, std::nullopt, std::nullopt});
  try {
    reason(s, SceneMethod::Auto);
    FAIL() << "no error";
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), "/objects");
  }
}

TEST(SceneReasoner, ContradictoryCertainObservationsAreAnError) {
  // A on B and A on C, both certain, contradict unique support (12).
  Scene s;
  for (const char* id : {"A", "B", "C"}) s.objects.push_back(SceneObject{id, "", std::string(id) != "A", std::nullopt, std::nullopt});
  s.observations.push_back(Observation{SpatialRelation::On, 0, 1, 1.0});
  s.observations.push_back(Observation{SpatialRelation::On, 0, 2, 1.0});
  EXPECT_THROW(reason(s, SceneMethod::Exact), InconsistentEvidence);
}

TEST(SceneReasoner, ForcedExactRefusesBeyondItsBudget) {
  std::mt19937_64 rng(3);
  const Scene s = randomScene(7, 1, 0.5, rng);
  SceneReasonerParams p;
  p.method = SceneMethod::Exact;
  p.enumerationMaxNodes = 1000;
  EXPECT_THROW(SceneReasoner(p).run(s), ModelTooLarge);
  p.method = SceneMethod::Auto;
  p.maxExactNonBase = 10;
  const SceneReasoning r = SceneReasoner(p).run(s);  // auto falls back and says why
  EXPECT_EQ(r.method, "approximate");
  EXPECT_NE(r.reason.find("exact refused"), std::string::npos) << r.reason;
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

// Geometric scenes give perceived values near e^-200 for far pairs. BP in the linear
// domain must not turn their underflowing products into a reported contradiction: the
// answer equals the log-domain run.
TEST(SceneReasoner, LinearDomainBPAgreesWithLogDomain) {
  for (std::size_t n : {6, 12}) {
    const Scene s = parsePerception(testing::syntheticScene(n));
    SceneReasonerParams logP;
    logP.method = SceneMethod::Approximate;
    SceneReasonerParams linP = logP;
    linP.sumProduct.logDomain = false;
    linP.maxProduct.logDomain = false;
    const SceneReasoning a = SceneReasoner(logP).run(s);
    SceneReasoning b;
    ASSERT_NO_THROW(b = SceneReasoner(linP).run(s)) << n << " objects";
    ASSERT_EQ(a.relations.size(), b.relations.size());
    for (std::size_t i = 0; i < a.relations.size(); ++i)
      EXPECT_NEAR(a.relations[i].marginal, b.relations[i].marginal, 1e-6) << n << " objects, relation " << i;
  }
}

}  // namespace
}  // namespace loci
