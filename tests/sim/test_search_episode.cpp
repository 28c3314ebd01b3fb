// Simulated search episodes: a placement in a constructed room is found by the view
// that first covers it, landmarks are searched where they really are, the belief after
// failures is the planner's Bayes update, and the episode table adds up.
#include <gtest/gtest.h>

#include <optional>
#include <set>

#include "search/view_coverage.h"
#include "sim/episode_table.h"
#include "sim/search_episode.h"
#include "tests/search/derivation_fixtures.h"

namespace loci {
namespace {

struct World {
  KnowledgeBase kb = testing::searchKnowledge();
  std::unique_ptr<ConceptualMap> map = testing::searchMap(kb);
  DerivedProblem d = ProblemDerivation::derive(*map, testing::searchPrototypes(), "book", {}, testing::quickDerivation());
  std::string office = "area" + std::to_string(*map->state().segmentation().areaOf(4));
};

const World& world() {
  static const World w;
  return w;
}

TEST(SearchEpisode, TargetIsFoundByTheFirstViewThatCoversItsCell) {
  const World& w = world();
  const DerivedProblem& d = w.d;
  const std::size_t c = *d.problem.findConfiguration("book IN " + w.office);
  const std::size_t a = d.problem.actionIndex("book IN " + w.office + " | direct");
  const StepEvaluation& step = d.actions[a].evaluation.steps.at(0);
  const DensityGrid& grid = step.density.cells.grid();
  ASSERT_GE(step.views.size(), 3u);
  const auto findWith = [&](std::size_t cell, std::size_t k) {
    HiddenPlacement h;
    h.configuration = c;
    h.room = d.configurations[c].room;
    h.targetCell = cell;
    h.target = grid.cellCentre(cell);
    SearchEpisode e(d, h);
    const EpisodeAction r = e.execute(a);
    EXPECT_TRUE(r.success);
    EXPECT_TRUE(e.found());
    ASSERT_EQ(r.views.size(), k + 1);
    EXPECT_EQ(e.views(), k + 1);
    EXPECT_TRUE(r.views.back().found);
    for (std::size_t m = 0; m < k; ++m) EXPECT_FALSE(r.views[m].covers);
    EXPECT_THROW(e.execute(a), InvalidArgument);  // found already
  };
  // For each view in visiting order, a cell it is the first to cover (if any); then a
  // target there from the third view on, and at the last such view.
  std::vector<std::uint8_t> seen(grid.size(), 0);
  std::vector<std::optional<std::size_t>> firstCovered(step.views.size());
  for (std::size_t k = 0; k < step.views.size(); ++k) {
    const std::vector<std::uint8_t> mask = ViewCoverage::coveredMask({step.views[k]}, grid);
    for (std::size_t cell = 0; cell < grid.size() && !firstCovered[k]; ++cell)
      if (mask[cell] && !seen[cell] && step.density.cells.values()[cell] > 0) firstCovered[k] = cell;
    for (std::size_t cell = 0; cell < grid.size(); ++cell) seen[cell] |= mask[cell];
  }
  std::optional<std::size_t> early, last;
  for (std::size_t k = 2; k < step.views.size(); ++k)
    if (firstCovered[k]) {
      if (!early) early = k;
      last = k;
    }
  ASSERT_TRUE(early.has_value());
  findWith(*firstCovered[*early], *early);
  if (*last != *early) findWith(*firstCovered[*last], *last);
  // A target in another room: every view runs, none finds it.
  SearchEpisode away(d, HiddenPlacement::absent());
  const EpisodeAction r = away.execute(a);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.views.size(), step.views.size());
  // Misses: with detection 0 a covering view does not find it.
  SeededRandom rng(3);
  SearchEpisodeParams blind;
  blind.detection = 0;
  SearchEpisode e(d, HiddenPlacement::place(d, c, rng), blind);
  EXPECT_FALSE(e.execute(a).success);
}

TEST(SearchEpisode, LandmarksAreSearchedWhereTheyStand) {
  const World& w = world();
  const DerivedProblem& d = w.d;
  const std::size_t c = *d.problem.findConfiguration("book ON table IN " + w.office);
  const std::size_t a = d.problem.actionIndex("book ON table IN " + w.office + " | table then book");
  std::size_t checked = 0;
  for (std::uint64_t seed = 1; seed <= 12 && checked < 2; ++seed) {
    SeededRandom rng(seed);
    const HiddenPlacement h = HiddenPlacement::place(d, c, rng);
    const Eigen::Vector3d table = h.landmarks.at({h.room, "table"});
    SearchEpisode e(d, h);
    const EpisodeAction r = e.execute(a);
    if (r.landmarksFound.empty()) continue;
    ++checked;
    // The book's views: the strategy with the table located where it really is, from
    // the view that found it.
    std::size_t tableViews = 0;
    while (r.views[tableViews].object == "table") ++tableViews;
    SearchConfiguration located = d.actions[a].strategy.configuration;
    located.links[0].landmark.located = true;
    located.links[0].landmark.pose = testing::poseAt(table);
    const Eigen::Vector2d from = r.views[tableViews - 1].view.position.head<2>();
    const StrategyEvaluation book = d.evaluators[h.room].evaluate(SearchStrategy::allFor(located)[0], from);
    ASSERT_LE(r.views.size() - tableViews, book.steps[0].views.size());
    for (std::size_t m = tableViews; m < r.views.size(); ++m) {
      EXPECT_EQ(r.views[m].object, "book");
      EXPECT_TRUE(r.views[m].view.equals(book.steps[0].views[m - tableViews]));
    }
  }
  EXPECT_EQ(checked, 2u);
}

TEST(SearchEpisode, BeliefAfterFailuresIsThePlannersBayesUpdate) {
  const World& w = world();
  const search::Problem& p = w.d.problem;
  SearchEpisodeParams params;
  params.planner.depth = 2;
  const EpisodeResult r = SearchEpisode(w.d, HiddenPlacement::absent(), params).run();
  EXPECT_FALSE(r.success);
  ASSERT_GE(r.actions.size(), 3u);
  EXPECT_NE(r.stop, search::StopReason::None);
  // Bayes' rule by hand over the configurations, action after action.
  std::vector<double> b;
  for (std::size_t c = 0; c < p.numConfigurations(); ++c) b.push_back(p.configuration(c).p);
  double absent = p.absent();
  std::size_t views = 0;
  for (const EpisodeAction& x : r.actions) {
    double succeed = 0;
    std::vector<double> det(p.numConfigurations(), 0.0);
    for (const search::Detection& dd : p.action(x.action).detect) det[dd.configuration] = dd.p;
    for (std::size_t c = 0; c < b.size(); ++c) succeed += b[c] * det[c];
    EXPECT_NEAR(x.successProbability, succeed, 1e-12);
    for (std::size_t c = 0; c < b.size(); ++c) b[c] = b[c] * (1 - det[c]) / (1 - succeed);
    absent /= 1 - succeed;
    for (std::size_t room = 0; room < p.numRooms(); ++room) {
      double mass = 0;
      for (std::size_t c : p.configurationsIn(room)) mass += b[c];
      EXPECT_NEAR(x.roomBelief[room], mass, 1e-12);
    }
    EXPECT_NEAR(x.roomBelief.back(), absent, 1e-12);
    views += x.views.size();
  }
  EXPECT_EQ(r.views, views);
}

TEST(EpisodeTable, RowsAddUpAndRepeatWithTheSeed) {
  const World& w = world();
  SearchEpisodeParams params;
  params.planner.depth = 1;
  params.seed = 5;
  const EpisodeTable t = EpisodeTable::run(w.d, 12, params);
  std::size_t freq = 0, success = 0;
  double views = 0;
  std::set<std::string> ids;
  for (const EpisodeTableRow& row : t.rows) {
    EXPECT_GT(row.frequency, 0u);
    EXPECT_LE(row.successes, row.frequency);
    if (row.configuration == "absent") {
      EXPECT_EQ(row.successes, 0u);
    }
    EXPECT_TRUE(ids.insert(row.configuration).second);
    freq += row.frequency;
    success += row.successes;
    views += row.meanViews * static_cast<double>(row.frequency);
  }
  EXPECT_EQ(freq, 12u);
  EXPECT_EQ(t.overall.frequency, 12u);
  EXPECT_EQ(t.overall.successes, success);
  EXPECT_NEAR(t.overall.meanViews * 12, views, 1e-9);
  EXPECT_EQ(EpisodeTable::run(w.d, 12, params).toJson().dump(), t.toJson().dump());
}

}  // namespace
}  // namespace loci
