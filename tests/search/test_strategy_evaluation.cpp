// Strategy evaluation: the costs and detection against enumeration of the step outcomes,
// and direct, indirect and mixed strategies evaluated in a small room.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"
#include "search/strategy_evaluator.h"
#include "search/view_sampler.h"
#include "search_fixtures.h"

namespace loci {
namespace {

using testing::object;

// Steps with random gains and tour costs.
std::vector<StepEvaluation> randomSteps(std::size_t n, std::uint64_t seed) {
  SeededRandom rng(seed);
  std::vector<StepEvaluation> steps(n);
  for (std::size_t k = 0; k < n; ++k) {
    StepEvaluation& s = steps[k];
    s.object = "o" + std::to_string(k);
    const std::size_t views = 1 + rng.index(4);
    double left = 0.5 + 0.5 * rng.uniform(), cost = 0;
    std::vector<double> prefix;
    for (std::size_t m = 0; m < views; ++m) {
      const double g = left * rng.uniform();
      left -= g;
      s.gains.push_back(g);
      cost += 0.5 + 5 * rng.uniform();
      prefix.push_back(cost);
    }
    s.detection = 0;
    double weighted = 0;
    for (std::size_t m = 0; m < views; ++m) {
      s.detection += s.gains[m];
      weighted += s.gains[m] * prefix[m];
    }
    s.cost = cost;
    s.successCost = weighted / s.detection;
    // Keep the prefix costs for the enumeration in the views' positions (x only).
    for (double c : prefix) {
      ViewCone v;
      v.position.x() = c;
      s.views.push_back(v);
    }
  }
  return steps;
}

// Every outcome: each step either finds its object at view m (probability g_m, cost
// T(m)) and the next step runs, or fails (1 - q, cost C) and the strategy ends.
void enumerate(const std::vector<StepEvaluation>& steps, std::size_t k, double p, double cost, double& pSuccess,
               double& costSuccess, double& costFailure, std::vector<double>& foundAndFailed) {
  if (k == steps.size()) {
    pSuccess += p;
    costSuccess += p * cost;
    return;
  }
  const StepEvaluation& s = steps[k];
  const double fail = p * (1 - s.detection);
  costFailure += fail * (cost + s.cost);
  for (std::size_t j = 0; j < k; ++j) foundAndFailed[j] += fail;
  for (std::size_t m = 0; m < s.gains.size(); ++m)
    enumerate(steps, k + 1, p * s.gains[m], cost + s.views[m].position.x(), pSuccess, costSuccess, costFailure,
              foundAndFailed);
}

TEST(StrategyEvaluation, CostsAndDetectionMatchEnumerationOfTheOutcomes) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    StrategyEvaluation e;
    e.steps = randomSteps(1 + seed % 3, seed);
    e.summarise();
    double pS = 0, cS = 0, cF = 0;
    std::vector<double> found(e.steps.size(), 0.0);
    enumerate(e.steps, 0, 1.0, 0.0, pS, cS, cF, found);
    EXPECT_NEAR(e.detection, pS, 1e-12);
    EXPECT_NEAR(e.costSuccess, cS / pS, 1e-9);
    EXPECT_NEAR(e.costFailure, cF / (1 - pS), 1e-9);
    ASSERT_EQ(e.foundOnFailure.size(), e.steps.size() - 1);
    for (std::size_t k = 0; k + 1 < e.steps.size(); ++k) {
      EXPECT_EQ(e.foundOnFailure[k].id, e.steps[k].object);
      EXPECT_NEAR(e.foundOnFailure[k].probabilityGivenFailure, found[k] / (1 - pS), 1e-12);
    }
  }
}

struct Room {
  SearchRegion region = SearchRegion::room("room1", 3.0, 2.5, 2.2);
  DensityGrid grid = region.grid(0.1);
  ChainObject book = object("book", GeometrySpec::box({0.2, 0.15, 0.04}));
  ChainObject table = object("table1", GeometrySpec::box({0.8, 0.6, 0.7}), RoomPlacement::floor());
  StrategyEvaluator evaluator = make();

  StrategyEvaluator make() const {
    ViewSamplerParams v;
    v.count = 150;
    v.seed = 3;
    return StrategyEvaluator(region, grid, ViewSampler(v).sample(region));
  }
  SearchConfiguration onTable() const {
    SearchConfiguration c;
    c.id = "book ON table1 IN room1";
    c.target = book;
    c.links = {{SpatialRelation::On, table}};
    return c;
  }
};

// The covered fraction of a density under a set of views, by testing every cell.
double coveredFraction(const CellDensity& d, const std::vector<ViewCone>& views) {
  double covered = 0;
  for (std::size_t c = 0; c < d.size(); ++c) {
    bool any = false;
    for (const auto& v : views) any = any || v.covers(d.grid().cellCentre(c));
    if (any) covered += d.values()[c];
  }
  return covered / d.mass();
}

void expectConsistentStep(const StepEvaluation& s, double mass, const ViewTourParams& tour) {
  if (s.stop == NbvStop::RemainingBelowThreshold) {
    EXPECT_GT(s.detection, 0.7);
  }
  EXPECT_NEAR(s.density.cells.mass(), mass, 1e-9);
  double q = 0, weighted = 0, travel = 0;
  Eigen::Vector2d at = s.start;
  for (std::size_t m = 0; m < s.views.size(); ++m) {
    q += s.gains[m];
    travel += (s.views[m].position.head<2>() - at).norm();
    at = s.views[m].position.head<2>();
    weighted += s.gains[m] * (travel + tour.perViewCost * static_cast<double>(m + 1));
  }
  EXPECT_NEAR(q, s.detection, 1e-9);
  EXPECT_NEAR(s.coveredMass, mass * s.detection, 1e-9);
  EXPECT_NEAR(s.detection, coveredFraction(s.density.cells, s.views), 1e-9);
  // The views are in visiting order: the cost is the travel along them.
  EXPECT_NEAR(s.cost, travel + tour.perViewCost * static_cast<double>(s.views.size()), 1e-9);
  EXPECT_NEAR(s.successCost, weighted / s.detection, 1e-9);
  EXPECT_EQ(s.tour.end(), at);
}

TEST(StrategyEvaluator, DirectAndIndirectStrategiesOfBookOnTable) {
  const Room r;
  const SearchConfiguration c = r.onTable();
  const std::vector<SearchStrategy> all = SearchStrategy::allFor(c);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].id, "book ON table1 IN room1 | direct");
  EXPECT_EQ(all[1].id, "book ON table1 IN room1 | table1 then book");
  EXPECT_EQ(all[0].kind(), StrategyKind::Direct);
  EXPECT_EQ(all[1].kind(), StrategyKind::Indirect);
  const Eigen::Vector2d start(0.3, 0.3);

  const StrategyEvaluation direct = r.evaluator.evaluate(all[0], start, 0.4);
  ASSERT_EQ(direct.steps.size(), 1u);
  expectConsistentStep(direct.steps[0], 0.4, ViewTourParams{});
  EXPECT_EQ(direct.steps[0].start, start);
  EXPECT_NEAR(direct.detection, direct.steps[0].detection, 1e-12);
  EXPECT_NEAR(direct.costSuccess, direct.steps[0].successCost, 1e-12);
  EXPECT_NEAR(direct.costFailure, direct.steps[0].cost, 1e-12);
  EXPECT_TRUE(direct.foundOnFailure.empty());
  // detect() of its own configuration is its detection.
  EXPECT_NEAR(r.evaluator.detect(direct, c), direct.detection, 1e-9);

  const StrategyEvaluation indirect = r.evaluator.evaluate(all[1], start, 0.4);
  ASSERT_EQ(indirect.steps.size(), 2u);
  EXPECT_EQ(indirect.steps[0].object, "table1");
  EXPECT_EQ(indirect.steps[1].object, "book");
  for (const auto& s : indirect.steps) expectConsistentStep(s, 0.4, ViewTourParams{});
  EXPECT_EQ(indirect.steps[1].start, indirect.steps[0].tour.end());
  // The table is assumed at the mean of its density: the room's centre, standing.
  ASSERT_TRUE(indirect.steps[0].assumedPose.has_value());
  EXPECT_NEAR((indirect.steps[0].assumedPose->position - Eigen::Vector3d(1.5, 1.25, 0.35)).norm(), 0, 1e-9);
  ChainObject located = r.table;
  located.located = true;
  located.pose = indirect.steps[0].assumedPose;
  EXPECT_TRUE(indirect.steps[1].density.cells.equals(
      r.evaluator.densities().chain(r.book, {{SpatialRelation::On, located}}, 0.4).cells, 1e-12));
  EXPECT_NEAR(indirect.detection, indirect.steps[0].detection * indirect.steps[1].detection, 1e-12);
  ASSERT_EQ(indirect.foundOnFailure.size(), 1u);
  EXPECT_EQ(indirect.foundOnFailure[0].id, "table1");
  const double q1 = indirect.steps[0].detection, q2 = indirect.steps[1].detection;
  EXPECT_NEAR(indirect.foundOnFailure[0].probabilityGivenFailure, q1 * (1 - q2) / (1 - q1 * q2), 1e-12);
  // detect(c) for the configuration with the table not located: the table step must
  // succeed, then the book step's views cover part of the marginalised density.
  const CellDensity own = r.evaluator.densities().chain(r.book, c.links).cells;
  EXPECT_NEAR(r.evaluator.detect(indirect, c), q1 * coveredFraction(own, indirect.steps[1].views), 1e-9);
  // ... and of "book somewhere in the room".
  SearchConfiguration anywhere;
  anywhere.id = "book IN room1";
  anywhere.target = r.book;
  const CellDensity uniform = r.evaluator.densities().inRoom(r.book).cells;
  EXPECT_NEAR(r.evaluator.detect(indirect, anywhere), q1 * coveredFraction(uniform, indirect.steps[1].views), 1e-9);

  // With the table found, searching the book on it is cheaper than at table height
  // anywhere in the room.
  SearchConfiguration found = c;
  found.links[0].landmark = located;
  const StrategyEvaluation afterwards = r.evaluator.evaluate(SearchStrategy::allFor(found)[0], start, 0.4);
  EXPECT_LT(afterwards.steps[0].views.size(), direct.steps[0].views.size());
  EXPECT_LT(afterwards.costFailure, direct.costFailure);
}

TEST(StrategyEvaluator, MixedStrategyAndItsChecks) {
  const Room r;
  SearchConfiguration c;
  c.id = "book IN box ON table1 IN room1";
  c.target = r.book;
  const ChainObject box = object("box", testing::openBox(0.3, 0.15));
  c.links = {{SpatialRelation::In, box}, {SpatialRelation::On, r.table}};
  const std::vector<SearchStrategy> all = SearchStrategy::allFor(c);
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[1].id, "book IN box ON table1 IN room1 | table1 then book");
  EXPECT_EQ(all[2].id, "book IN box ON table1 IN room1 | box then book");
  EXPECT_EQ(all[3].id, "book IN box ON table1 IN room1 | table1 then box then book");
  EXPECT_EQ(all[1].kind(), StrategyKind::Mixed);
  EXPECT_EQ(all[2].kind(), StrategyKind::Mixed);
  EXPECT_EQ(all[3].kind(), StrategyKind::Indirect);
  EXPECT_EQ(all[3].searchFirst, (std::vector<std::size_t>{1, 0}));
  // "The box at a height compatible with being on the table", then the book in it.
  const StrategyEvaluation mixed = r.evaluator.evaluate(all[2], {0.3, 0.3});
  ASSERT_EQ(mixed.steps.size(), 2u);
  EXPECT_EQ(mixed.kind, StrategyKind::Mixed);
  EXPECT_TRUE(mixed.steps[0].density.cells.equals(
      r.evaluator.densities().chain(box, {{SpatialRelation::On, r.table}}).cells, 1e-12));
  for (const auto& s : mixed.steps) expectConsistentStep(s, 1.0, ViewTourParams{});

  SearchStrategy bad = all[3];
  bad.searchFirst = {0, 1};
  EXPECT_THROW(r.evaluator.evaluate(bad, {0.3, 0.3}), InvalidArgument);
  bad.searchFirst = {2};
  EXPECT_THROW(r.evaluator.evaluate(bad, {0.3, 0.3}), InvalidArgument);
  SearchConfiguration locatedTable = c;
  locatedTable.links[1].landmark = testing::located(r.table, {1.5, 1.25, 0.35});
  bad.configuration = locatedTable;
  bad.searchFirst = {1};
  EXPECT_THROW(r.evaluator.evaluate(bad, {0.3, 0.3}), InvalidArgument);
  EXPECT_EQ(SearchStrategy::allFor(locatedTable).size(), 2u);
  EXPECT_THROW(r.evaluator.evaluate(all[0], {0.3, 0.3}, 0.0), InvalidArgument);
}

}  // namespace
}  // namespace loci
