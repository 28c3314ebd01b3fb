// The search problem derived from the conceptual map: its prior against the map's
// beliefs and the relation priors computed here, the odds rule against enumeration of
// the rooms, a perceived scene's marginals on the chains, validation and round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "engine/base/error.h"
#include "scene/scene_reasoner.h"
#include "search/configuration_prior.h"
#include "tests/search/derivation_fixtures.h"

namespace loci {
namespace {

using testing::quickDerivation;
using testing::searchKnowledge;
using testing::searchMap;
using testing::searchPrototypes;

AreaId areaOf(const ConceptualMap& map, PlaceId p) { return *map.state().segmentation().areaOf(p); }

std::map<std::string, double> priorById(const search::Problem& p) {
  std::map<std::string, double> out;
  for (std::size_t c = 0; c < p.numConfigurations(); ++c) out[p.configuration(c).id] = p.configuration(c).p;
  return out;
}

TEST(ConfigurationPrior, RoomProbabilitiesAreTheRoomsConditionedOnAtMostOneHoldingTheTarget) {
  SeededRandom rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + rng.index(4);
    std::vector<double> q(n);
    for (double& x : q) x = rng.uniform();
    // Enumerate which rooms hold an object; keep the worlds with at most one.
    std::vector<double> want(n + 1, 0.0);
    for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask) {
      if (__builtin_popcountll(mask) > 1) continue;
      double p = 1;
      for (std::size_t r = 0; r < n; ++r) p *= (mask >> r & 1) ? q[r] : 1 - q[r];
      want[mask == 0 ? n : static_cast<std::size_t>(__builtin_ctzll(mask))] += p;
    }
    double z = 0;
    for (double w : want) z += w;
    const std::vector<double> got = ConfigurationPrior::roomProbabilities(q);
    for (std::size_t r = 0; r <= n; ++r) EXPECT_NEAR(got[r], want[r] / z, 1e-12);
  }
  EXPECT_EQ(ConfigurationPrior::roomProbabilities({0.3, 1.0, 0.5}), (std::vector<double>{0, 1, 0, 0}));
  EXPECT_THROW(ConfigurationPrior::roomProbabilities({1.0, 1.0}), InconsistentEvidence);
  EXPECT_THROW(ConfigurationPrior::roomProbabilities({1.5}), InvalidArgument);
}

TEST(ProblemDerivation, PriorIsTheMapsPresencesTimesTheChainsOfTheRelationPriors) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const DerivedProblem d = ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, quickDerivation());
  const search::Problem& p = d.problem;
  const std::string hall = "area" + std::to_string(areaOf(*map, 1)), office = "area" + std::to_string(areaOf(*map, 4));
  ASSERT_EQ(p.rooms(), (std::vector<std::string>{hall, office, "placeholder6"}));
  EXPECT_EQ(p.placeName(p.startPlace()), hall);

  // The placeholder behind door 6, next to the hallway: phi normalised per row.
  const std::vector<double> hb = map->categoryBelief(areaOf(*map, 1));
  const double phi[3][3] = {{0.5, 1.0, 0.2}, {1.0, 0.1, 0.1}, {0.2, 0.1, 0.1}};
  std::vector<double> ph(3, 0.0);
  for (int c = 0; c < 3; ++c)
    for (int e = 0; e < 3; ++e) ph[e] += hb[c] * phi[c][e] / (phi[c][0] + phi[c][1] + phi[c][2]);
  const auto presence = [&](const std::vector<double>& belief, double h, double o, double b) {
    return belief[0] * h + belief[1] * o + belief[2] * b;
  };
  // P(at least one): the knowledge's presence per category (hallway, office, bathroom).
  struct Room {
    std::string id;
    double book, table, box;
  };
  const std::vector<Room> rooms = {
      {hall, map->presence(areaOf(*map, 1), "book"), map->presence(areaOf(*map, 1), "table"),
       map->presence(areaOf(*map, 1), "box")},
      {office, map->presence(areaOf(*map, 4), "book"), map->presence(areaOf(*map, 4), "table"),
       map->presence(areaOf(*map, 4), "box")},
      {"placeholder6", presence(ph, 0.0, 0.8, 0.05), presence(ph, 0.3, 0.9, 0.05), presence(ph, 0.2, 0.5, 0.1)}};
  double z = 1;
  for (const Room& r : rooms) z += r.book / (1 - r.book);
  EXPECT_NEAR(p.absent(), 1 / z, 1e-12);
  std::map<std::string, double> want;
  for (const Room& r : rooms) {
    const double pr = r.book / (1 - r.book) / z;
    const double onTable = 0.4 * r.table, inBox = 0.3 * r.box;
    want["book IN " + r.id] = pr * (1 - onTable - inBox);
    want["book ON table IN " + r.id] = pr * onTable;
    want["book IN box IN " + r.id] = pr * inBox * (1 - 0.5 * r.table);
    want["book IN box ON table IN " + r.id] = pr * inBox * 0.5 * r.table;
  }
  const auto got = priorById(p);
  ASSERT_EQ(got.size(), want.size());
  for (const auto& [id, value] : want) {
    ASSERT_TRUE(got.count(id)) << id;
    EXPECT_NEAR(got.at(id), value, 1e-12) << id;
  }
}

TEST(ProblemDerivation, ActionsAreEveryStrategyWithTheEvaluatorsNumbers) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const ProblemDerivationParams params = quickDerivation();
  const DerivedProblem d = ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, params);
  const search::Problem& p = d.problem;
  // Per room: IN room (1 strategy), ON table (2), IN box (2), IN box ON table (4).
  ASSERT_EQ(p.numActions(), 3u * 9u);
  ASSERT_EQ(d.actions.size(), p.numActions());
  for (std::size_t a = 0; a < p.numActions(); ++a) {
    const search::Action& x = p.action(a);
    const DerivedAction& da = d.actions[a];
    EXPECT_EQ(x.id, da.strategy.id);
    EXPECT_EQ(x.room, da.room);
    const double exploration = d.rooms[x.room].room.placeholder() ? params.explorationCost : 0.0;
    EXPECT_DOUBLE_EQ(x.costSuccess, da.evaluation.costSuccess + exploration);
    EXPECT_DOUBLE_EQ(x.costFailure, da.evaluation.costFailure + exploration);
    // detect(a, own configuration) is the strategy's detection.
    const std::size_t own = *p.findConfiguration(da.strategy.configuration.id);
    double detectOwn = 0;
    for (const search::Detection& det : x.detect)
      if (det.configuration == own) detectOwn = det.p;
    EXPECT_NEAR(detectOwn, da.evaluation.detection, 1e-9) << x.id;
    // In the placeholder every other action has explored it: each lists the others.
    if (exploration > 0) {
      EXPECT_EQ(x.afterFailed.size(), p.actionsIn(x.room).size() - 1) << x.id;
      for (const search::CostAfterFailure& f : x.afterFailed) EXPECT_LE(f.costFailure, da.evaluation.costFailure + 1e-9);
    }
  }
  // Found the table, the book ON table after it is cheaper than searching the table again.
  const std::string office = "area" + std::to_string(areaOf(*map, 4));
  const search::Action& onTable = p.action(p.actionIndex("book ON table IN " + office + " | table then book"));
  const search::Action& inBox = p.action(p.actionIndex("book IN box ON table IN " + office + " | table then book"));
  bool listed = false;
  for (const search::CostAfterFailure& f : inBox.afterFailed)
    if (p.action(f.action).id == onTable.id) listed = f.costFailure < inBox.costFailure;
  EXPECT_TRUE(listed);
  EXPECT_GT(p.futureCost(), 0.0);
}

TEST(ProblemDerivation, DerivedProblemValidatesAndRoundTrips) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const DerivedProblem d = ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, quickDerivation());
  double sum = d.problem.absent();
  for (std::size_t c = 0; c < d.problem.numConfigurations(); ++c) sum += d.problem.configuration(c).p;
  EXPECT_NEAR(sum, 1.0, 1e-12);
  const search::Problem back = search::Problem::fromJsonText(d.problem.toJson().dump(), "derived");
  EXPECT_TRUE(back.equals(d.problem, 0.0));
  EXPECT_EQ(back.toJson().dump(), d.problem.toJson().dump());
}

TEST(ProblemDerivation, PerceivedSceneGivesLocatedLandmarksWeighedByTheSceneMarginals) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  Scene scene;
  SceneObject table;
  table.id = "table1";
  table.objectClass = "table";
  table.base = true;
  table.geometry = GeometrySpec::box({0.8, 0.6, 0.7});
  table.pose = testing::poseAt({2.2, 3.0, 0.35});
  SceneObject box;
  box.id = "box1";
  box.objectClass = "box";
  box.geometry = testing::openBox(0.3, 0.15);
  box.pose = testing::poseAt({2.2, 3.0, 0.7});
  scene.objects = {table, box};
  const DerivedProblem d =
      ProblemDerivation::derive(*map, searchPrototypes(), "book", {{"4", scene, "scene.json"}}, quickDerivation());
  const search::Problem& p = d.problem;
  const std::string office = "area" + std::to_string(areaOf(*map, 4));
  const std::size_t r = *p.findRoom(office);
  EXPECT_TRUE(d.rooms[r].perceived);
  EXPECT_EQ(d.rooms[r].landmarks, (std::vector<std::string>{"table1", "box1"}));
  // The room's share, as without the scene (the scene says nothing about the book).
  double room = 0;
  for (std::size_t c : p.configurationsIn(r)) room += p.configuration(c).p;
  const SceneReasoning reasoning = SceneReasoner().run(scene);
  std::map<std::pair<SpatialRelation, std::string>, double> m;
  for (const SceneRelation& x : reasoning.relations)
    if (reasoning.objectIds[x.trajector] == "box1") m[{x.relation, reasoning.objectIds[x.landmark]}] = x.marginal;
  const double on = m[{SpatialRelation::On, "table1"}], in = m[{SpatialRelation::In, "table1"}];
  ASSERT_GT(on, 0.9);
  const auto got = priorById(p);
  EXPECT_NEAR(got.at("book IN " + office), room * (1 - 0.4 - 0.3), 1e-12);
  EXPECT_NEAR(got.at("book ON table1 IN " + office), room * 0.4, 1e-12);
  EXPECT_NEAR(got.at("book IN box1 ON table1 IN " + office), room * 0.3 * on, 1e-12);
  const double rest = room * 0.3 * (1 - on - in);
  if (rest > 0) {
    EXPECT_NEAR(got.at("book IN box1 IN " + office), rest, 1e-12);
  }
  // Located landmarks: only direct strategies, one per configuration.
  for (std::size_t c : p.configurationsIn(r)) EXPECT_TRUE(p.findAction(p.configuration(c).id + " | direct").has_value());
  EXPECT_EQ(p.actionsIn(r).size(), p.configurationsIn(r).size());
}

TEST(ProblemDerivation, BadInputIsRefusedNamingItsSource) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const ObjectPrototypes proto = searchPrototypes();
  EXPECT_THROW(ProblemDerivation::derive(*map, proto, "teapot", {}, quickDerivation()), InvalidArgument);
  Scene s;
  try {
    ProblemDerivation::derive(*map, proto, "book", {{"area77", s, "x.json"}}, quickDerivation());
    FAIL();
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("x.json"), std::string::npos) << e.what();
  }
  SceneObject floating;  // a non-base object with nothing to stand on: no world
  floating.id = "cup";
  floating.objectClass = "box";
  floating.geometry = GeometrySpec::box({0.1, 0.1, 0.1});
  floating.pose = testing::poseAt({2.0, 3.0, 1.0});
  s.objects = {floating};
  try {
    ProblemDerivation::derive(*map, proto, "book", {{"4", s, "scene.json"}}, quickDerivation());
    FAIL();
  } catch (const DataError& e) {
    EXPECT_EQ(e.file(), "scene.json") << e.what();
    EXPECT_EQ(e.path().rfind("/objects", 0), 0u) << e.what();
  }
  ProblemDerivationParams bad = quickDerivation();
  bad.start = "nowhere";
  EXPECT_THROW(ProblemDerivation::derive(*map, proto, "book", {}, bad), InvalidArgument);
}

}  // namespace
}  // namespace loci
