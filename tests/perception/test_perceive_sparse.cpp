// perceiveSparse (the broad phase) against the brute-force pair loop that evaluates
// the exact ON and IN models on every ordered pair, on seeded random scenes of boxes on
// and above tables, some objects without geometry, some observations.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "geometry/world_shape.h"
#include "perception/perceive_relations.h"

namespace loci {
namespace {

Scene randomTableScene(std::size_t tables, std::size_t objects, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene s;
  for (std::size_t t = 0; t < tables; ++t) {
    SceneObject table;
    table.id = "table" + std::to_string(t);
    table.base = true;
    table.geometry = GeometrySpec::box({1.0, 1.0, 0.05});
    table.pose = Pose{};
    table.pose->position = {2.0 * static_cast<double>(t), 0.0, 0.7};
    s.objects.push_back(table);
  }
  for (std::size_t k = 0; k < objects; ++k) {
    SceneObject o;
    o.id = "o" + std::to_string(k);
    if (u(rng) > 0.1) {  // one in ten without geometry
      const Eigen::Vector3d size(0.05 + 0.2 * u(rng), 0.05 + 0.2 * u(rng), 0.03 + 0.1 * u(rng));
      o.geometry = GeometrySpec::box(size);
      Pose p;
      const double t = std::floor(u(rng) * static_cast<double>(tables));
      // Resting on the table, a little above it, or anywhere up to 0.5 m higher.
      const double lift = u(rng) < 0.5 ? 0.0 : (u(rng) < 0.5 ? 0.05 * u(rng) : 0.5 * u(rng));
      p.position = {2.0 * t + u(rng) - 0.5, u(rng) - 0.5, 0.725 + size.z() / 2 + lift};
      if (u(rng) < 0.3) p.orientation = Eigen::Quaterniond(1.0, 0.0, 0.0, u(rng)).normalized();
      o.pose = p;
    }
    s.objects.push_back(o);
  }
  const std::size_t n = s.objects.size();
  for (int k = 0; k < 5; ++k) {
    const std::size_t x = tables + static_cast<std::size_t>(u(rng) * static_cast<double>(objects));
    const std::size_t y = static_cast<std::size_t>(u(rng) * static_cast<double>(n));
    if (x != y) s.observations.push_back(Observation{u(rng) < 0.5 ? SpatialRelation::On : SpatialRelation::In, x, y, u(rng)});
  }
  return s;
}

// The brute-force loop: every ordered pair, the models evaluated directly.
std::vector<PerceivedRelation> bruteForce(const Scene& s) {
  const OnModel on;
  const InModel in;
  std::vector<PerceivedRelation> out;
  for (std::size_t x = 0; x < s.objects.size(); ++x) {
    if (s.objects[x].base) continue;
    for (std::size_t y = 0; y < s.objects.size(); ++y) {
      if (x == y) continue;
      for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In}) {
        PerceivedRelation pr{r, x, y, std::nullopt, PerceptionSource::None};
        if (const Observation* ob = s.observation(r, x, y)) {
          pr.p = ob->p, pr.source = PerceptionSource::Observation;
        } else if (s.objects[x].hasShape() && s.objects[y].hasShape()) {
          const WorldShape a = WorldShape::place(*s.objects[x].geometry, *s.objects[x].pose);
          const WorldShape b = WorldShape::place(*s.objects[y].geometry, *s.objects[y].pose);
          pr.p = r == SpatialRelation::On ? on.value(a, b) : in.value(a, b);
          pr.source = PerceptionSource::Geometry;
        }
        out.push_back(pr);
      }
    }
  }
  return out;
}

void expectSame(const PerceivedRelation& a, const PerceivedRelation& b, const std::string& what) {
  EXPECT_EQ(a.relation, b.relation) << what;
  EXPECT_EQ(a.trajector, b.trajector) << what;
  EXPECT_EQ(a.landmark, b.landmark) << what;
  EXPECT_EQ(a.source, b.source) << what;
  ASSERT_EQ(a.p.has_value(), b.p.has_value()) << what;
  if (a.p) {
    EXPECT_NEAR(*a.p, *b.p, 1e-12) << what;
  }
}

TEST(PerceiveSparse, SameAsTheBruteForcePairLoopWithoutItsGeometricZeros) {
  std::mt19937 rng(2024);
  std::size_t zeros = 0, positive = 0, evaluated = 0, all = 0;
  for (auto [tables, objects] : {std::pair<std::size_t, std::size_t>{1, 6}, {2, 15}, {4, 40}}) {
    const Scene s = randomTableScene(tables, objects, rng);
    const auto brute = bruteForce(s);
    PerceptionStats stats;
    const auto sparse = perceiveSparse(s, {}, &stats);
    std::size_t next = 0;
    for (const PerceivedRelation& b : brute) {
      if (b.geometricZero()) {
        ++zeros;
        continue;
      }
      positive += b.source == PerceptionSource::Geometry ? 1 : 0;
      ASSERT_LT(next, sparse.size());
      expectSame(sparse[next++], b, s.objects[b.trajector].id + " " + s.objects[b.landmark].id);
    }
    EXPECT_EQ(next, sparse.size());
    // The dense list is the brute-force one, zeros included.
    const auto dense = perceiveRelations(s);
    ASSERT_EQ(dense.size(), brute.size());
    for (std::size_t i = 0; i < brute.size(); ++i) expectSame(dense[i], brute[i], "dense entry " + std::to_string(i));
    evaluated += stats.evaluatedPairs;
    all += brute.size() / 2;
  }
  EXPECT_GT(zeros, 1000u);  // both kinds of pair occur
  EXPECT_GT(positive, 20u);
  EXPECT_LT(evaluated, all / 4);  // the broad phase leaves most pairs out
}

TEST(PerceiveSparse, ReachIsWhereTheOnDistanceTermFallsBelowNegligible) {
  const OnModel on;
  const double reach = on.zeroBeyondGap();
  EXPECT_GT(reach, 0.0);
  EXPECT_LT(on.distanceTerm(reach * (1 + 1e-9)), OnParams{}.negligible);
  EXPECT_GE(on.distanceTerm(reach * (1 - 1e-9)), OnParams{}.negligible);
}

}  // namespace
}  // namespace loci
