// Exploration in derived search problems: frontiers of the map, the placeholder's
// category belief and presence against direct computation, and a planner that goes to
// a likely placeholder before an unlikely known room, and the reverse.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "search/frontier.h"
#include "search/planner.h"
#include "tests/search/derivation_fixtures.h"

namespace loci {
namespace {

using testing::quickDerivation;
using testing::searchKnowledge;
using testing::searchMap;
using testing::searchMapJson;
using testing::searchPrototypes;

TEST(Frontier, DoorsLeadingOutOfTheKnownMapAreFrontiers) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const std::vector<Frontier> f = findFrontiers(map->state());
  ASSERT_EQ(f.size(), 1u);  // door 3 links the hallway and the room; door 6 leads nowhere yet
  EXPECT_EQ(f[0].doors, (std::vector<PlaceId>{6}));
  EXPECT_EQ(f[0].neighbour, *map->state().segmentation().areaOf(1));
  // Walking through door 6 into a new place makes it an ordinary doorway.
  nlohmann::json more = searchMapJson();
  more["places"].push_back({{"id", 7}, {"x", 0}, {"y", -3}});
  more["edges"].push_back({6, 7});
  EXPECT_TRUE(findFrontiers(searchMap(kb, more)->state()).empty());
}

TEST(Frontier, PlaceholderBeliefIsTheConnectivityGivenTheNeighboursCategory) {
  for (double office : {1.0, 0.3}) {
    const KnowledgeBase kb = searchKnowledge(office);
    const DefaultKnowledge& k = kb.knowledge();
    const double phi[3][3] = {{0.5, office, 1.2 - office}, {office, 0.1, 0.1}, {1.2 - office, 0.1, 0.1}};
    for (const std::vector<double>& nb : {std::vector<double>{1, 0, 0}, {0.2, 0.5, 0.3}, {0, 0, 1}}) {
      const std::vector<double> got = placeholderCategoryBelief(k, nb);
      double sum = 0;
      for (int e = 0; e < 3; ++e) {
        double want = 0;
        for (int c = 0; c < 3; ++c) want += nb[c] * phi[c][e] / (phi[c][0] + phi[c][1] + phi[c][2]);
        EXPECT_NEAR(got[e], want, 1e-12);
        sum += got[e];
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
      // Presence: the knowledge's P(at least one) per category, mixed by the belief.
      EXPECT_NEAR(presenceUnderBelief(k, got, "book"), got[0] * 0.0 + got[1] * 0.8 + got[2] * 0.05, 1e-12);
    }
    EXPECT_THROW(placeholderCategoryBelief(k, {0.5, 0.5}), InvalidArgument);
    EXPECT_THROW(presenceUnderBelief(k, {1, 0, 0}, "teapot"), InvalidArgument);
  }
}

TEST(Frontier, DerivedPlaceholderRoomCarriesItsBeliefAndTheCostOfExploringIt) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  const DerivedProblem d = ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, quickDerivation());
  const std::size_t ph = *d.problem.findRoom("placeholder6");
  const DerivedRoom& r = d.rooms[ph];
  ASSERT_TRUE(r.room.placeholder());
  const std::vector<double> want = placeholderCategoryBelief(kb.knowledge(), map->categoryBelief(*map->state().segmentation().areaOf(1)));
  for (std::size_t c = 0; c < want.size(); ++c) EXPECT_NEAR(r.room.categoryBelief[c], want[c], 1e-12);
  EXPECT_NEAR(r.targetPresence, presenceUnderBelief(kb.knowledge(), want, "book"), 1e-12);
  // Travel: from the hallway's entry (place 1 or 2) to door 6, then half the depth in.
  const search::Problem& p = d.problem;
  const std::size_t hall = *p.findRoom("area" + std::to_string(*map->state().segmentation().areaOf(1)));
  EXPECT_NEAR(p.travelCost(hall, ph), 1.5 + 1.5, 1e-9);  // entry place 1 (ties: smaller id), 1.5 m to door 6
  ProblemDerivationParams off = quickDerivation();
  off.rooms.placeholders = false;
  EXPECT_FALSE(ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, off).problem.findRoom("placeholder6"));
}

// The room the planner searches first ("room" for the known room off the hallway):
// with no book in hallways, either that room or the placeholder, whichever is more
// likely to hold it.
std::string firstRoom(double officeNextToHallway, const std::string& roomLooks) {
  const KnowledgeBase kb = searchKnowledge(officeNextToHallway);
  const auto map = searchMap(kb, searchMapJson(roomLooks));
  const DerivedProblem d = ProblemDerivation::derive(*map, searchPrototypes(), "book", {}, quickDerivation());
  const search::BeliefState s(d.problem);
  const auto a = search::Planner().nextAction(s);
  EXPECT_TRUE(a.has_value());
  const std::string id = d.rooms[d.problem.action(*a).room].room.id;
  return id == "area" + std::to_string(*map->state().segmentation().areaOf(4)) ? "room" : id;
}

TEST(Frontier, PlannerTradesExploringAPlaceholderAgainstSearchingKnownRooms) {
  // The room looks like a bathroom (books rare) and doors off hallways lead to offices.
  EXPECT_EQ(firstRoom(1.0, "bathroom"), "placeholder6");
  // The room looks like an office and doors off hallways lead to bathrooms.
  EXPECT_EQ(firstRoom(0.05, "office"), "room");
}

}  // namespace
}  // namespace loci
