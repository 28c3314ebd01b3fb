// The policies: exhaustive search against brute-force enumeration of every order, the
// decomposed policies against exhaustive search where the decomposition is exact, the
// room lists, and the plan under repeated failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "engine/base/error.h"
#include "search/decomposed_planner.h"
#include "search/exhaustive_planner.h"
#include "search/planner.h"
#include "search/room_sequencer.h"
#include "tests/search/reference_search.h"
#include "tests/search/planner_fixtures.h"

namespace loci::search {
namespace {

constexpr FutureCost kKinds[] = {FutureCost::Constant, FutureCost::SelfConsistent, FutureCost::Proportional};
constexpr int kEquation[] = {7, 8, 9};

double relTol(double v) { return 1e-9 * (1 + std::abs(v)); }

TEST(ExhaustivePlanner, LookaheadEqualsBruteForceOverAllOrders) {
  SeededRandom rng(21);
  for (int trial = 0; trial < 12; ++trial) {
    const double threshold = trial % 2 ? 0.0 : 0.05 + 0.15 * rng.uniform();
    const Problem p(searchtest::smallProblem(rng, {2 + rng.index(2), 2, 2 + rng.index(2) / 2, false, threshold}));
    ASSERT_LE(p.numActions(), 6u);
    const searchtest::ReferenceSearch ref(p.data());
    for (std::size_t depth = 1; depth <= 3; ++depth)
      for (int k = 0; k < 3; ++k) {
        const Lookahead l = ExhaustivePlanner({depth, kKinds[k]}).lookahead(BeliefState(p));
        const double want = ref.bestValue(depth, kEquation[k]);
        EXPECT_NEAR(l.value, want, relTol(want)) << "trial " << trial << " depth " << depth << " eq " << kEquation[k];
      }
  }
}

TEST(ExhaustivePlanner, FullDepthPlanIsTheOptimalOrder) {
  SeededRandom rng(22);
  for (int trial = 0; trial < 10; ++trial) {
    const double threshold = trial % 2 ? 0.0 : 0.05 + 0.2 * rng.uniform();
    const Problem p(searchtest::smallProblem(rng, {2, 2, 3, false, threshold}));
    const searchtest::ReferenceSearch ref(p.data());
    const double optimum = ref.bestValue(p.numActions(), 8);  // every walk ends at a stop: exact
    const Plan plan = Planner({Policy::Exhaustive, p.numActions()}).plan(p);
    EXPECT_NEAR(plan.cost.expectedCost, optimum, relTol(optimum)) << trial;
    EXPECT_NEAR(ref.expectedCost(plan.sequence), plan.cost.expectedCost, relTol(optimum));
    // No shallower exhaustive plan beats the optimum.
    for (std::size_t d = 1; d < 4; ++d)
      EXPECT_GE(Planner({Policy::Exhaustive, d}).plan(p).cost.expectedCost, optimum - relTol(optimum));
  }
}

TEST(DecomposedPlanner, OneRoomOfIndependentConfigurationsIsOptimal) {
  SeededRandom rng(23);
  for (int trial = 0; trial < 15; ++trial) {
    const std::size_t n = 2 + rng.index(4);
    const Problem p(searchtest::smallProblem(rng, {1, n, n, true, 0.0}));
    const searchtest::ReferenceSearch ref(p.data());
    const double optimum = ref.bestValue(p.numActions(), 8);
    for (Policy policy : {Policy::Eq7, Policy::Eq8, Policy::Eq9})
      for (std::size_t depth = 1; depth <= 3; ++depth) {
        const Plan plan = Planner({policy, depth}).plan(p);
        EXPECT_NEAR(plan.cost.expectedCost, optimum, relTol(optimum)) << trial << " depth " << depth;
      }
  }
}

TEST(DecomposedPlanner, EqualsExhaustiveWhenEachRoomHasOneAction) {
  // Room choices are then action choices: the two look-aheads see the same sequences.
  SeededRandom rng(24);
  for (int trial = 0; trial < 12; ++trial) {
    const double threshold = trial % 2 ? 0.0 : 0.05 + 0.1 * rng.uniform();
    const Problem p(searchtest::smallProblem(rng, {2 + rng.index(4), 1 + rng.index(2), 1, false, threshold}));
    BeliefState s(p);
    for (std::size_t step = 0; step < 3 && s.stopReason() == StopReason::None; ++step) {
      for (std::size_t depth = 1; depth <= 4; ++depth)
        for (FutureCost kind : kKinds) {
          const Lookahead d = DecomposedPlanner({depth, kind}).lookahead(s);
          const Lookahead plain = DecomposedPlanner({depth, kind, false}).lookahead(s);
          const Lookahead e = ExhaustivePlanner({depth, kind}).lookahead(s);
          EXPECT_NEAR(d.value, e.value, relTol(e.value));
          EXPECT_NEAR(plain.value, e.value, relTol(e.value));
          EXPECT_EQ(plain.leaves, e.leaves);
          EXPECT_LE(d.leaves, e.leaves);
        }
      s.fail(*Planner().nextAction(s));
    }
  }
}

TEST(DecomposedPlanner, MergingStatesKeepsTheBestValue) {
  SeededRandom rng(27);
  for (int trial = 0; trial < 20; ++trial) {
    const Problem p(searchtest::smallProblem(rng, {2 + rng.index(3), 2, 1 + rng.index(3), false, 0.02}));
    BeliefState s(p);
    for (std::size_t step = 0; step < 4 && s.stopReason() == StopReason::None; ++step) {
      for (std::size_t depth = 1; depth <= 5; ++depth)
        for (FutureCost kind : kKinds) {
          const Lookahead merged = DecomposedPlanner({depth, kind, true}).lookahead(s);
          const Lookahead plain = DecomposedPlanner({depth, kind, false}).lookahead(s);
          EXPECT_NEAR(merged.value, plain.value, relTol(plain.value));
          EXPECT_LE(merged.leaves, plain.leaves);
        }
      s.fail(*Planner().nextAction(s));
    }
  }
}

TEST(DecomposedPlanner, NeverBeatsTheOptimumAndStaysClose) {
  SeededRandom rng(25);
  for (int trial = 0; trial < 8; ++trial) {
    const Problem p(searchtest::smallProblem(rng, {2, 2, 3, false, 0.05}));
    const searchtest::ReferenceSearch ref(p.data());
    const double optimum = ref.bestValue(p.numActions(), 8);
    const Plan plan = Planner({Policy::Eq8, 3}).plan(p);
    EXPECT_GE(plan.cost.expectedCost, optimum - relTol(optimum));
    EXPECT_LE(plan.cost.expectedCost, 1.5 * optimum);
  }
}

// One room: a cheap enabler e that finds little, and s that is expensive until e failed.
nlohmann::json enablerRoom() {
  return nlohmann::json::parse(R"({
    "target": "book", "start": "room", "rooms": ["room"], "travel": [],
    "absent": 0.1, "stop_threshold": 0.0, "future_cost": 50.0,
    "configurations": [
      {"id": "book IN room", "room": "room", "p": 0.3},
      {"id": "book ON table IN room", "room": "room", "p": 0.1},
      {"id": "book IN box ON table IN room", "room": "room", "p": 0.5}],
    "actions": [
      {"id": "sweep", "room": "room", "cost_success": 5.0, "cost_failure": 10.0, "detect": {"book IN room": 0.8}},
      {"id": "table, then book ON it", "room": "room", "cost_success": 4.0, "cost_failure": 6.0,
       "detect": {"book ON table IN room": 0.9}},
      {"id": "table, box, then book", "room": "room", "cost_success": 20.0, "cost_failure": 40.0,
       "detect": {"book IN box ON table IN room": 0.9},
       "after_failed": [{"action": "table, then book ON it", "cost_success": 1.0, "cost_failure": 2.0}]}]
  })");
}

TEST(RoomSequencer, IndexOrderForIndependentActions) {
  SeededRandom rng(26);
  const Problem p(searchtest::smallProblem(rng, {1, 5, 5, true, 0.0}));
  Projection pr = BeliefState(p).projection();
  const std::vector<std::size_t> list = RoomSequencer::order(pr, 0);
  ASSERT_EQ(list.size(), 5u);
  for (std::size_t k = 1; k < list.size(); ++k) {
    const auto ratio = [&](std::size_t a) { return pr.successMass(a) / pr.localCosts(a).failure; };
    EXPECT_GE(ratio(list[k - 1]), ratio(list[k]));
  }
  EXPECT_EQ(pr.depth(), 0u);  // restored
}

TEST(RoomSequencer, ForwardProjectionKeepsTheEnabler) {
  const Problem p = Problem::fromJson(enablerRoom());
  const searchtest::ReferenceSearch ref(p.data());
  Projection pr = BeliefState(p).projection();
  const std::vector<std::size_t> list = RoomSequencer::order(pr, 0);
  // The index rule alone starts with the sweep (0.24 / 10 > 0.09 / 6 > 0.45 / 40); the
  // projection finds that the table first, then the box at its reduced cost, is cheaper.
  std::vector<std::size_t> order(3);
  std::iota(order.begin(), order.end(), 0);
  double optimum = std::numeric_limits<double>::infinity();
  do optimum = std::min(optimum, ref.expectedCost(order));
  while (std::next_permutation(order.begin(), order.end()));
  EXPECT_NEAR(ref.expectedCost(list), optimum, 1e-12);
  EXPECT_EQ(list.front(), 1u);
  EXPECT_LT(std::find(list.begin(), list.end(), 1), std::find(list.begin(), list.end(), 2));
  EXPECT_NEAR(Planner({Policy::Eq8, 1}).plan(p).cost.expectedCost, optimum, 1e-12);
}

TEST(Planner, PlanIsNextActionAfterEachFailure) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  for (Policy policy : {Policy::Eq7, Policy::Eq8, Policy::Eq9, Policy::Exhaustive}) {
    const Planner planner({policy, 2});
    const Plan plan = planner.plan(p);
    BeliefState s(p);
    std::vector<std::size_t> seq;
    while (const auto a = planner.nextAction(s)) {
      seq.push_back(*a);
      s.fail(*a);
    }
    EXPECT_EQ(seq, plan.sequence);
    EXPECT_NE(plan.cost.stop, StopReason::None);
    EXPECT_EQ(plan.cost.steps.size(), plan.sequence.size());
    EXPECT_GE(plan.msPerAction, 0.0);
  }
  EXPECT_THROW(Planner(PlannerParams{Policy::Eq8, 0}), InvalidArgument);
}

TEST(Planner, RefusesLookaheadsTooLargeToFinish) {
  SeededRandom rng(28);
  const Problem p(searchtest::smallProblem(rng, {4, 2, 3, false, 0.0}));  // 12 actions
  const BeliefState s(p);
  // 12 * 11 * 10 sequences, against a limit of 1000.
  EXPECT_THROW(ExhaustivePlanner({3, FutureCost::SelfConsistent, 1000}).lookahead(s), ModelTooLarge);
  EXPECT_NO_THROW(ExhaustivePlanner({2, FutureCost::SelfConsistent, 1000}).lookahead(s));
  // 4^6 room sequences plainly; merged, C(8, 5) * 4 * 4 = 896.
  EXPECT_THROW(DecomposedPlanner({6, FutureCost::SelfConsistent, false, 1000}).lookahead(s), ModelTooLarge);
  EXPECT_NO_THROW(DecomposedPlanner({6, FutureCost::SelfConsistent, true, 1000}).lookahead(s));
  try {
    Planner({Policy::Exhaustive, 12}).plan(p);
    ADD_FAILURE() << "12! sequences accepted";
  } catch (const ModelTooLarge& e) {
    EXPECT_NE(std::string(e.what()).find("smaller depth"), std::string::npos);
  }
}

}  // namespace
}  // namespace loci::search
