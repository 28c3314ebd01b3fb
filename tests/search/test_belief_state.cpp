// The belief state: Bayes' rule after failures (eq. 2) against direct conditioning on
// all failures at once, success probabilities, costs with travel and after_failed, the
// stop rule, and the errors.
#include <gtest/gtest.h>

#include <sstream>

#include "engine/base/error.h"
#include "search/belief_state.h"
#include "tests/search/reference_search.h"
#include "tests/search/planner_fixtures.h"

namespace loci::search {
namespace {

TEST(BeliefState, SequentialUpdatesEqualDirectConditioning) {
  SeededRandom rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const Problem p(searchtest::smallProblem(rng, {3, 3, 3, false, 0.0}));
    const searchtest::ReferenceSearch ref(p.data());
    BeliefState s(p);
    std::vector<std::size_t> failed;
    // Fail the actions in a random order; compare after every step.
    std::vector<std::size_t> order;
    for (std::size_t a = 0; a < p.numActions(); ++a) order.insert(order.begin() + rng.index(order.size() + 1), a);
    for (std::size_t a : order) {
      EXPECT_NEAR(s.successProbability(a), ref.success(a, failed), 1e-12);
      if (!(1 - s.successProbability(a) > 0)) break;
      s.fail(a);
      failed.push_back(a);
      const std::vector<double> want = ref.posterior(failed);
      for (std::size_t c = 0; c < p.numConfigurations(); ++c) EXPECT_NEAR(s.probability(c), want[c], 1e-12);
      EXPECT_NEAR(s.absent(), want.back(), 1e-12);
      double room0 = 0;
      for (std::size_t c : p.configurationsIn(0)) room0 += want[c];
      EXPECT_NEAR(s.roomProbability(0), room0, 1e-12);
      EXPECT_EQ(s.place(), p.action(a).room);
      EXPECT_TRUE(s.executed(a));
    }
    EXPECT_EQ(s.history(), failed);
  }
}

TEST(BeliefState, CostsAddTravelAndDropAfterTheEnabler) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  BeliefState s(p);
  const std::size_t table = p.actionIndex("table1 then book ON table1");
  const std::size_t direct = p.actionIndex("book ON table1, direct");
  const std::size_t crate = p.actionIndex("crate");
  EXPECT_DOUBLE_EQ(s.costs(table).success, 8.0 + 10.0);  // corridor -> room1
  EXPECT_DOUBLE_EQ(s.costs(direct).failure, 18.0 + 10.0);
  EXPECT_DOUBLE_EQ(s.successProbability(table), 0.30 * 0.8);
  s.fail(table);
  EXPECT_EQ(p.placeName(s.place()), "room1");
  EXPECT_DOUBLE_EQ(s.costs(direct).success, 3.0);  // no travel, the table is known
  EXPECT_DOUBLE_EQ(s.costs(direct).failure, 5.0);
  EXPECT_DOUBLE_EQ(s.costs(crate).failure, 9.0 + 20.0);  // room1 -> room2
  // p(book ON table1) = 0.3 * 0.2 / (1 - 0.24)
  EXPECT_NEAR(s.probability(0), 0.06 / 0.76, 1e-15);
}

TEST(BeliefState, StopRule) {
  nlohmann::json doc = searchtest::issueProblem();
  const Problem p = Problem::fromJson(doc);
  EXPECT_EQ(BeliefState(p).stopReason(), StopReason::None);
  // Every room below the threshold from the start.
  doc["stop_threshold"] = 0.6;
  const Problem high = Problem::fromJson(doc);
  EXPECT_EQ(BeliefState(high).stopReason(), StopReason::BelowThreshold);
  // A threshold of 0 is never undercut: the search runs until no action is left.
  doc["stop_threshold"] = 0.0;
  const Problem zero = Problem::fromJson(doc);
  BeliefState s(zero);
  for (std::size_t a = 0; a < zero.numActions(); ++a) {
    EXPECT_EQ(s.stopReason(), StopReason::None);
    s.fail(a);
  }
  EXPECT_EQ(s.stopReason(), StopReason::NoActionLeft);
  // The threshold compares each room's probability, which grows as others are searched.
  doc["absent"] = 0.3;
  doc["configurations"][0]["p"] = 0.2;
  doc["configurations"][1]["p"] = 0.15;
  doc["configurations"][2]["p"] = 0.35;
  doc["stop_threshold"] = 0.3;
  const Problem mid = Problem::fromJson(doc);
  BeliefState t(mid);
  EXPECT_EQ(t.stopReason(), StopReason::None);  // room1 holds 0.35
  t.fail(mid.actionIndex("table1 then book ON table1"));
  EXPECT_LT(t.roomProbability(0), 0.3);
  EXPECT_NEAR(t.roomProbability(1), 0.35 / 0.84, 1e-15);  // room2 rose above 0.35
  EXPECT_EQ(t.stopReason(), StopReason::None);
  t.fail(mid.actionIndex("crate"));
  EXPECT_GE(t.roomProbability(0), 0.3);  // room1 back above the threshold
  EXPECT_EQ(t.stopReason(), StopReason::None);
  t.fail(mid.actionIndex("book in room1"));
  EXPECT_TRUE(t.available(mid.actionIndex("book ON table1, direct")));
  EXPECT_EQ(t.stopReason(), StopReason::BelowThreshold);
}

TEST(BeliefState, GivenBeliefAndErrors) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  BeliefState s(p);
  s.fail(0);
  const std::vector<double> b = {s.probability(0), s.probability(1), s.probability(2), s.absent()};
  const BeliefState t(p, b, {0}, s.place());
  EXPECT_TRUE(t.equals(s, 1e-15));
  EXPECT_THROW(BeliefState(p, {0.5, 0.5, 0.5, 0.0}, {}, 0), InvalidArgument);  // sum 1.5
  EXPECT_THROW(BeliefState(p, {0.5, 0.5}, {}, 0), InvalidArgument);            // wrong size
  EXPECT_THROW(BeliefState(p, b, {0, 0}, 0), InvalidArgument);                 // executed twice
  EXPECT_THROW(BeliefState(p, b, {}, 7), InvalidArgument);                     // no place 7
  EXPECT_THROW(s.fail(0), InvalidArgument);  // at most once
  EXPECT_THROW(s.fail(99), InvalidArgument);
  // An action that finds the target with certainty cannot fail.
  nlohmann::json doc = searchtest::issueProblem();
  doc["actions"][3]["detect"]["book IN crate IN room2"] = 1.0;
  const Problem q = Problem::fromJson(doc);
  BeliefState u(q, {0.0, 0.0, 1.0, 0.0}, {}, q.startPlace());
  EXPECT_DOUBLE_EQ(u.successProbability(3), 1.0);
  EXPECT_THROW(u.fail(3), InconsistentEvidence);
  std::ostringstream os;
  s.print(os);
  EXPECT_NE(os.str().find("book IN crate IN room2"), std::string::npos);
}

}  // namespace
}  // namespace loci::search
