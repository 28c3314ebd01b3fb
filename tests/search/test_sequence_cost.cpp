// The expected cost of given sequences (eqs. 4-6, E = 0 at the stop) against the
// independent implementation in reference_search.h, and the planners' unnormalised
// projection against the same numbers.
#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "search/lookahead.h"
#include "search/sequence_cost.h"
#include "tests/search/reference_search.h"
#include "tests/search/planner_fixtures.h"

namespace loci::search {
namespace {

std::vector<std::size_t> shuffled(SeededRandom& rng, std::size_t n) {
  std::vector<std::size_t> v;
  for (std::size_t a = 0; a < n; ++a) v.insert(v.begin() + rng.index(v.size() + 1), a);
  return v;
}

TEST(SequenceCost, MatchesTheIndependentEquations) {
  SeededRandom rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const double threshold = trial % 3 == 0 ? 0.0 : 0.02 + 0.2 * rng.uniform();
    const Problem p(searchtest::smallProblem(rng, {1 + rng.index(3), 1 + rng.index(3), 1 + rng.index(3), false, threshold}));
    const searchtest::ReferenceSearch ref(p.data());
    const std::vector<std::size_t> order = shuffled(rng, p.numActions());
    const SequenceCost got = evaluateSequence(BeliefState(p), order);
    EXPECT_NEAR(got.expectedCost, ref.expectedCost(order), 1e-9 * (1 + got.expectedCost)) << trial;
    // Q_n is the probability that every executed action failed.
    std::vector<std::size_t> executed;
    for (const SequenceStep& s : got.steps) executed.push_back(s.action);
    double q = 1;
    for (std::size_t k = 0; k < executed.size(); ++k)
      q *= 1 - ref.success(executed[k], std::vector<std::size_t>(executed.begin(), executed.begin() + k));
    EXPECT_NEAR(got.failureProbability, q, 1e-12);
    if (got.steps.size() < order.size()) {
      EXPECT_NE(got.stop, StopReason::None);
    }
  }
}

TEST(SequenceCost, TheIssueExampleByHand) {
  const Problem p = Problem::fromJson(searchtest::issueProblem());
  // table (room1), then crate (room2), threshold 0.05 never reached before the end.
  const std::vector<std::size_t> seq = {0, 3};
  const SequenceCost c = evaluateSequence(BeliefState(p), seq);
  ASSERT_EQ(c.steps.size(), 2u);
  const double p1 = 0.3 * 0.8, p2 = 0.4 * 0.9 / (1 - p1);
  const double c1 = p1 * (8 + 10) + (1 - p1) * (14 + 10);
  const double c2 = c1 + (1 - p1) * (p2 * (6 + 20) + (1 - p2) * (9 + 20));
  EXPECT_NEAR(c.steps[1].successProbability, p2, 1e-15);
  EXPECT_NEAR(c.expectedCost, c2, 1e-12);
  EXPECT_NEAR(c.failureProbability, (1 - p1) * (1 - p2), 1e-15);
  EXPECT_EQ(c.stop, StopReason::None);  // two actions in room1 are left
}

TEST(SequenceCost, ProjectionAgreesWithTheNormalisedPath) {
  SeededRandom rng(8);
  for (int trial = 0; trial < 30; ++trial) {
    const Problem p(searchtest::smallProblem(rng, {2, 2, 3, false, 0.0}));
    const BeliefState start(p);
    Projection pr = start.projection();
    const std::vector<std::size_t> order = shuffled(rng, p.numActions());
    const SequenceCost c = evaluateSequence(start, order);
    for (const SequenceStep& s : c.steps) {
      pr.push(s.action);
      EXPECT_NEAR(pr.cost(), s.cost, 1e-9 * (1 + s.cost));
      EXPECT_NEAR(pr.failure(), s.failure, 1e-12);
    }
    // Pop restores exactly.
    while (pr.depth() > 0) pr.pop();
    EXPECT_EQ(pr.cost(), 0.0);
    EXPECT_EQ(pr.failure(), start.projection().failure());
    for (std::size_t k = 0; k < p.numConfigurations(); ++k) EXPECT_EQ(pr.mass(k), start.probability(k));
  }
}

TEST(SequenceCost, StopsAtTheStopRuleAndRejectsRepeats) {
  nlohmann::json doc = searchtest::issueProblem();
  doc["stop_threshold"] = 0.45;
  const Problem p = Problem::fromJson(doc);
  // A high threshold ends the sequence early; the reference cuts it at the same step.
  const std::vector<std::size_t> seq = {0, 1, 2, 3};
  const SequenceCost c = evaluateSequence(BeliefState(p), seq);
  const searchtest::ReferenceSearch ref(p.data());
  EXPECT_NEAR(c.expectedCost, ref.expectedCost(seq), 1e-12);
  const std::vector<std::size_t> twice = {0, 0};
  EXPECT_THROW(evaluateSequence(BeliefState(p), twice), InvalidArgument);
  BeliefState after(p);
  after.fail(0);
  const std::vector<std::size_t> again = {0};
  EXPECT_THROW(evaluateSequence(after, again), InvalidArgument);
  const std::vector<std::size_t> unknown = {9};
  EXPECT_THROW(evaluateSequence(BeliefState(p), unknown), InvalidArgument);
}

TEST(FutureCost, TheThreeEstimates) {
  const FutureCostModel seven{FutureCost::Constant, 0.1, 300.0};
  const FutureCostModel eight{FutureCost::SelfConsistent, 0.1, 300.0};
  const FutureCostModel nine{FutureCost::Proportional, 0.1, 300.0};
  EXPECT_DOUBLE_EQ(seven.estimate(50, 0.4), 50 + 0.4 * 300);
  EXPECT_DOUBLE_EQ(eight.estimate(50, 0.4), 50 / 0.6);
  EXPECT_DOUBLE_EQ(nine.estimate(50, 0.4), 50 / (1 - 0.4 * (0.4 - 0.1) / 0.9));
  // At Q_n = Qbar eq. (9) assumes no cost is left.
  EXPECT_DOUBLE_EQ(nine.estimate(50, 0.1), 50);
  // Nothing found: unbounded, not NaN.
  EXPECT_EQ(eight.estimate(50, 1.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(eight.estimate(0, 1.0), 0.0);
}

}  // namespace
}  // namespace loci::search
