// The Gibbs sampler over forest-form worlds (scene/spatial_world_sampler.h) against
// the exact forest enumeration: marginals within a stated error on seeded random scenes
// (uninformative and informative), every visited best world satisfies the axioms, and
// bad starts are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "engine/base/error.h"
#include "perception/perceive_relations.h"
#include "scene/spatial_world_enumeration.h"
#include "scene/spatial_world_sampler.h"
#include "tests/scene/spatial_world_fixtures.h"
#include "sim/random_scenes.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci {
namespace {

using namespace spatialtest;

// Every object directly on the last object (a base): a world of the axioms.
RelationValues allOnLastBase(const Scene& s) {
  RelationValues w(s.objects.size());
  const std::size_t b = s.objects.size() - 1;
  for (std::size_t x = 0; x < b; ++x)
    if (!s.objects[x].base) w.set(SpatialRelation::On, x, b), w.set(SpatialRelation::OnT, x, b);
  return w;
}

TEST(SpatialWorldSampler, MarginalsApproachTheExactOnes) {
  std::mt19937_64 rng(404);
  double sumError = 0, maxError = 0;
  std::size_t atoms = 0;
  for (auto [n, b] : {std::pair<std::size_t, std::size_t>{4, 1}, {4, 2}, {5, 1}, {5, 2}}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Scene s = testing::randomScene(n, b, trial == 0 ? 0.0 : 0.8, rng, 0.0, 0.2);
      const auto perceived = perceiveRelations(s);
      const SpatialWorlds exact = SpatialWorldEnumeration::run(bases(s), perceived);
      SpatialWorldSamplerParams p;
      p.sweeps = 3000;
      p.maxSeconds = 1e9;  // a fixed amount of work, whatever the machine's load
      p.seed = 7 + static_cast<std::uint64_t>(trial);
      const SpatialSamples est = SpatialWorldSampler::run(bases(s), perceived, allOnLastBase(s), p);
      EXPECT_EQ(est.sweeps, p.sweeps);
      EXPECT_FALSE(est.timeLimited);
      for (std::size_t i = 0; i < exact.n * exact.n; ++i)
        for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT}) {
          const double e = std::abs(est.marginal(r, i / exact.n, i % exact.n) - exact.marginal(r, i / exact.n, i % exact.n));
          sumError += e;
          maxError = std::max(maxError, e);
          ++atoms;
        }
      // The best world visited satisfies the axioms and weighs at most the MAP.
      const auto violations = testing::checkSpatialAxioms(toWorld(s, est.best));
      EXPECT_TRUE(violations.empty()) << (violations.empty() ? "" : violations.front().describe());
      EXPECT_LE(est.bestLogWeight, exact.mapLogScore + 1e-12);
    }
  }
  // Loopy BP's marginals on such scenes are off by 0.10-0.16 on average
  // (bench_scene_accuracy); the sampler's must be an order of magnitude closer.
  const double mean = sumError / static_cast<double>(atoms);
  std::cout << "sampler vs exact: mean |error| " << mean << ", max " << maxError << " over " << atoms << " atoms\n";
  EXPECT_LT(mean, 0.01);
  EXPECT_LT(maxError, 0.08);
}

TEST(SpatialWorldSampler, RefusesAStartThatIsNoWorld) {
  std::mt19937_64 rng(5);
  const Scene s = testing::randomScene(4, 1, 0.0, rng, 0.0, 0.2);
  RelationValues bad(s.objects.size());  // nothing supported: (11) fails
  EXPECT_THROW(SpatialWorldSampler::run(bases(s), {}, bad), InvalidArgument);
}

}  // namespace
}  // namespace loci
