// The explicit search problem: the issue's document reads, writes back exactly, and every
// malformed variant is a DataError naming the JSON path of the bad value.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <sstream>
#include <string>

#include "engine/base/error.h"
#include "search/problem.h"
#include "tests/search/planner_fixtures.h"
#include "tests/support/temp_dir.h"

namespace loci::search {
namespace {

using Json = nlohmann::json;

TEST(SearchProblem, ReadsTheIssueDocument) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  EXPECT_EQ(p.target(), "book");
  ASSERT_EQ(p.numRooms(), 2u);
  EXPECT_EQ(p.numPlaces(), 3u);  // the corridor is a place, not a room
  EXPECT_EQ(p.placeName(p.startPlace()), "corridor");
  EXPECT_DOUBLE_EQ(p.travelCost(p.startPlace(), 0), 10.0);
  EXPECT_DOUBLE_EQ(p.travelCost(1, 0), 20.0);  // symmetric
  EXPECT_DOUBLE_EQ(p.travelCost(1, p.startPlace()), 15.0);
  ASSERT_EQ(p.numConfigurations(), 3u);
  ASSERT_EQ(p.numActions(), 4u);
  EXPECT_EQ(p.action(0).detect.size(), 1u);
  EXPECT_DOUBLE_EQ(p.action(0).detect[0].p, 0.8);
  EXPECT_EQ(p.actionsIn(0).size(), 3u);
  ASSERT_EQ(p.action(2).afterFailed.size(), 1u);
  EXPECT_EQ(p.action(2).afterFailed[0].action, 0u);
}

TEST(SearchProblem, RoundTripIsExact) {
  const Json doc = searchtest::issueProblem();
  const Problem p = Problem::fromJson(doc);
  const Json written = Json::parse(p.toJson().dump());
  EXPECT_EQ(written, doc);
  const Problem back = Problem::fromJson(written);
  EXPECT_TRUE(back.equals(p, 0.0));
  EXPECT_EQ(back.toJson().dump(), p.toJson().dump());
}

TEST(SearchProblem, RoundTripOfAwkwardNumbersIsBitExact) {
  Json doc = searchtest::issueProblem();
  // Probabilities that are not short decimals, and a cost that needs 17 digits.
  const double third = 1.0 / 3.0;
  doc["configurations"][0]["p"] = third;
  doc["configurations"][1]["p"] = 0.95 - third - 0.25;
  doc["configurations"][2]["p"] = 0.25;
  doc["actions"][1]["cost_failure"] = 14.000000000000002;
  const Problem p = Problem::fromJson(doc);
  const Problem back = Problem::fromJsonText(p.toJson().dump());
  EXPECT_EQ(back.configuration(0).p, third);
  EXPECT_EQ(back.action(1).costFailure, 14.000000000000002);
  EXPECT_TRUE(back.equals(p, 0.0));
}

TEST(SearchProblem, ShortestTravelPathAndStartInARoom) {
  Json doc = searchtest::issueProblem();
  doc["travel"] = Json::parse(R"([["corridor", "room1", 10.0], ["corridor", "room2", 15.0]])");
  const Problem p = Problem::fromJson(doc);
  EXPECT_DOUBLE_EQ(p.travelCost(0, 1), 25.0);  // through the corridor
  doc["start"] = "room1";
  doc["travel"] = Json::parse(R"([["room1", "room2", 7.5]])");
  const Problem q = Problem::fromJson(doc);
  EXPECT_EQ(q.numPlaces(), 2u);
  EXPECT_EQ(q.startPlace(), 0u);
  EXPECT_DOUBLE_EQ(q.travelCost(q.startPlace(), 1), 7.5);
}

TEST(SearchProblem, PrintsAndFindsIds) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  std::ostringstream os;
  p.print(os);
  EXPECT_NE(os.str().find("book ON table1 IN room1"), std::string::npos);
  EXPECT_EQ(p.findConfiguration("book IN crate IN room2"), 2u);
  EXPECT_FALSE(p.findAction("nope"));
  EXPECT_THROW(p.actionIndex("nope"), InvalidArgument);
}

// A mutation of the issue document and the JSON path its error must name.
struct Malformed {
  std::string what;
  std::function<void(Json&)> mutate;
  std::string path;
};

TEST(SearchProblem, MalformedProblemsNameTheJsonPath) {
  const std::vector<Malformed> cases = {
      {"sum above 1", [](Json& d) { d["absent"] = 0.2; }, "/configurations"},
      {"sum below 1", [](Json& d) { d["configurations"][0]["p"] = 0.3 - 2e-9; }, "/configurations"},
      {"p outside [0, 1]", [](Json& d) { d["configurations"][1]["p"] = -0.1; }, "/configurations/1/p"},
      {"absent outside", [](Json& d) { d["absent"] = 1.5; }, "/absent"},
      {"threshold outside", [](Json& d) { d["stop_threshold"] = -0.01; }, "/stop_threshold"},
      {"negative future cost", [](Json& d) { d["future_cost"] = -1.0; }, "/future_cost"},
      {"unknown room of a configuration", [](Json& d) { d["configurations"][2]["room"] = "room9"; },
       "/configurations/2/room"},
      {"unknown room of an action", [](Json& d) { d["actions"][1]["room"] = "attic"; }, "/actions/1/room"},
      {"unknown configuration", [](Json& d) { d["actions"][0]["detect"]["book IN sock"] = 0.5; },
       "/actions/0/detect/book IN sock"},
      {"a slash in an id is escaped", [](Json& d) { d["actions"][0]["detect"]["a/b"] = 0.5; },
       "/actions/0/detect/a~1b"},
      {"detect in another room", [](Json& d) { d["actions"][0]["detect"]["book IN crate IN room2"] = 0.5; },
       "/actions/0/detect/book IN crate IN room2"},
      {"detect above 1", [](Json& d) { d["actions"][0]["detect"]["book ON table1 IN room1"] = 1.2; },
       "/actions/0/detect/book ON table1 IN room1"},
      {"detect below 0", [](Json& d) { d["actions"][1]["detect"]["book IN room1"] = -0.2; },
       "/actions/1/detect/book IN room1"},
      {"negative cost", [](Json& d) { d["actions"][1]["cost_success"] = -3.0; }, "/actions/1/cost_success"},
      {"negative failure cost", [](Json& d) { d["actions"][2]["cost_failure"] = -1e-3; }, "/actions/2/cost_failure"},
      {"negative travel", [](Json& d) { d["travel"][1][2] = -15.0; }, "/travel/1/2"},
      {"duplicate configuration", [](Json& d) { d["configurations"][1]["id"] = d["configurations"][0]["id"]; },
       "/configurations/1/id"},
      {"duplicate action", [](Json& d) { d["actions"][2]["id"] = d["actions"][0]["id"]; }, "/actions/2/id"},
      {"duplicate room", [](Json& d) { d["rooms"].push_back("room1"); }, "/rooms/2"},
      {"travel pair twice", [](Json& d) { d["travel"].push_back(Json::array({"room1", "corridor", 10.0})); },
       "/travel/3"},
      {"travel pair inconsistent", [](Json& d) { d["travel"].push_back(Json::array({"room2", "room1", 21.0})); },
       "/travel/3"},
      {"travel to itself", [](Json& d) { d["travel"][0][1] = "corridor"; }, "/travel/0"},
      {"travel to an unknown place", [](Json& d) { d["travel"][2][1] = "garden"; }, "/travel/2/1"},
      {"travel entry shape", [](Json& d) { d["travel"][0] = Json::array({"corridor", "room1"}); }, "/travel/0"},
      {"unreachable room", [](Json& d) { d["travel"] = Json::parse(R"([["corridor", "room1", 10.0]])"); },
       "/actions/3/room"},
      {"wrong type of p", [](Json& d) { d["configurations"][0]["p"] = "0.3"; }, "/configurations/0/p"},
      {"wrong type of rooms", [](Json& d) { d["rooms"] = "room1"; }, "/rooms"},
      {"wrong type of a room", [](Json& d) { d["rooms"][0] = 1; }, "/rooms/0"},
      {"wrong type of detect", [](Json& d) { d["actions"][0]["detect"] = Json::array(); }, "/actions/0/detect"},
      {"wrong type of cost", [](Json& d) { d["actions"][0]["cost_failure"] = nullptr; }, "/actions/0/cost_failure"},
      {"missing member", [](Json& d) { d.erase("absent"); }, "/"},
      {"missing action member", [](Json& d) { d["actions"][1].erase("cost_success"); }, "/actions/1"},
      {"unknown key", [](Json& d) { d["stop_treshold"] = 0.1; }, "/stop_treshold"},
      {"unknown action key", [](Json& d) { d["actions"][0]["costs"] = 1; }, "/actions/0/costs"},
      {"after_failed unknown action", [](Json& d) { d["actions"][2]["after_failed"][0]["action"] = "x"; },
       "/actions/2/after_failed/0/action"},
      {"after_failed itself", [](Json& d) { d["actions"][2]["after_failed"][0]["action"] = d["actions"][2]["id"]; },
       "/actions/2/after_failed/0/action"},
      {"after_failed other room", [](Json& d) { d["actions"][0]["after_failed"] = Json::parse(R"([{"action": "crate",
           "cost_success": 1.0, "cost_failure": 2.0}])"); }, "/actions/0/after_failed/0/action"},
      {"after_failed negative cost", [](Json& d) { d["actions"][2]["after_failed"][0]["cost_failure"] = -2.0; },
       "/actions/2/after_failed/0/cost_failure"},
      {"not an object", [](Json& d) { d = Json::array(); }, "/"},
  };
  for (const Malformed& m : cases) {
    Json doc = searchtest::issueProblem();
    m.mutate(doc);
    try {
      Problem::fromJson(doc);
      ADD_FAILURE() << m.what << ": accepted";
    } catch (const DataError& e) {
      EXPECT_EQ(e.path(), m.path) << m.what << ": " << e.what();
    }
  }
}

TEST(SearchProblem, CodeBuiltDataIsCheckedWithTheSamePaths) {
  ProblemData d = Problem::fromJson(searchtest::issueProblem()).data();
  d.actions[1].costFailure = std::numeric_limits<double>::quiet_NaN();
  try {
    Problem{d};
    ADD_FAILURE() << "NaN cost accepted";
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), "/actions/1/cost_failure");
  }
  d = Problem::fromJson(searchtest::issueProblem()).data();
  d.actions[0].detect.push_back(d.actions[0].detect[0]);  // listed twice
  EXPECT_THROW(Problem{d}, DataError);
}

TEST(SearchProblem, FileErrorsNameTheFile) {
  loci::testing::TempDir dir("loci-search-problem");
  Json doc = searchtest::issueProblem();
  doc["absent"] = 0.5;
  const std::string path = dir.write("bad.json", doc.dump());
  try {
    Problem::fromFile(path);
    ADD_FAILURE();
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), path + ":/configurations");
  }
  EXPECT_THROW(Problem::fromFile(dir.write("syntax.json", "{\"target\": ")), FormatError);
  EXPECT_THROW(Problem::fromFile((dir.path() / "missing.json").string()), FormatError);
}

}  // namespace
}  // namespace loci::search
