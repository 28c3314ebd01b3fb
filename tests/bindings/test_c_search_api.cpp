// The C API's object search against the C++ library fed the same document.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "bindings/c/loci.h"
#include "search/belief_state.h"
#include "search/planner.h"
#include "search/problem.h"

namespace {

std::string example() { return std::string(LOCI_SOURCE_DIR) + "/examples/search/book_two_rooms.json"; }

TEST(CSearchApi, PlanAndLoopMatchTheLibrary) {
  loci_search_problem* p = nullptr;
  ASSERT_EQ(loci_search_problem_from_file(example().c_str(), &p), LOCI_OK) << loci_last_error();
  const loci::search::Problem ref = loci::search::Problem::fromFile(example());
  ASSERT_EQ(loci_search_problem_num_actions(p), ref.numActions());
  ASSERT_EQ(loci_search_problem_num_configurations(p), ref.numConfigurations());
  EXPECT_EQ(std::string(loci_search_problem_action_id(p, 2)), ref.action(2).id);
  EXPECT_EQ(std::string(loci_search_problem_configuration_id(p, 1)), ref.configuration(1).id);
  EXPECT_EQ(loci_search_problem_action_id(p, ref.numActions()), nullptr);
  size_t idx = 99;
  ASSERT_EQ(loci_search_problem_action_index(p, ref.action(3).id.c_str(), &idx), LOCI_OK);
  EXPECT_EQ(idx, 3u);

  // The JSON round trip: size query first, then the text.
  size_t needed = 0;
  EXPECT_EQ(loci_search_problem_to_json(p, nullptr, 0, &needed), LOCI_ERR_INVALID_ARGUMENT);
  std::vector<char> text(needed);
  ASSERT_EQ(loci_search_problem_to_json(p, text.data(), text.size(), nullptr), LOCI_OK);
  EXPECT_EQ(std::string(text.data()), ref.toJson().dump());

  const loci_search_policy policies[] = {LOCI_SEARCH_EQ7, LOCI_SEARCH_EQ8, LOCI_SEARCH_EQ9, LOCI_SEARCH_EXHAUSTIVE};
  for (size_t k = 0; k < 4; ++k) {
    loci_search_plan* plan = nullptr;
    ASSERT_EQ(loci_search_plan_new(p, policies[k], 2, &plan), LOCI_OK) << loci_last_error();
    const loci::search::Plan want = loci::search::Planner({loci::search::kPolicies[k], 2}).plan(ref);
    ASSERT_EQ(loci_search_plan_length(plan), want.sequence.size());
    for (size_t s = 0; s < want.sequence.size(); ++s) {
      size_t a = 0;
      ASSERT_EQ(loci_search_plan_action(plan, s, &a), LOCI_OK);
      EXPECT_EQ(a, want.sequence[s]);
    }
    EXPECT_DOUBLE_EQ(loci_search_plan_expected_cost(plan), want.cost.expectedCost);
    EXPECT_GE(loci_search_plan_ms_per_action(plan), 0.0);
    size_t a = 0;
    EXPECT_EQ(loci_search_plan_action(plan, want.sequence.size(), &a), LOCI_ERR_INVALID_ARGUMENT);

    // The same sequence from the loop: next action, fail, next action ...
    loci_search_state* s = nullptr;
    ASSERT_EQ(loci_search_state_new(p, &s), LOCI_OK);
    loci::search::BeliefState mirror(ref);
    std::vector<size_t> seq;
    for (;;) {
      int has = -1;
      ASSERT_EQ(loci_search_next_action(s, policies[k], 2, &has, &a), LOCI_OK) << loci_last_error();
      if (!has) break;
      seq.push_back(a);
      ASSERT_EQ(loci_search_state_fail(s, a), LOCI_OK) << loci_last_error();
      mirror.fail(a);
      std::vector<double> b(ref.numConfigurations() + 1);
      ASSERT_EQ(loci_search_state_belief(s, b.data(), b.size()), LOCI_OK);
      for (size_t c = 0; c < ref.numConfigurations(); ++c) EXPECT_DOUBLE_EQ(b[c], mirror.probability(c));
      EXPECT_DOUBLE_EQ(b.back(), mirror.absent());
    }
    EXPECT_EQ(seq, want.sequence);
    EXPECT_EQ(loci_search_state_stopped(s), 1);
    EXPECT_EQ(loci_search_state_fail(s, seq.front()), LOCI_ERR_INVALID_ARGUMENT);  // at most once
    loci_search_state_free(s);
    loci_search_plan_free(plan);
  }
  loci_search_problem_free(p);
}

TEST(CSearchApi, GivenBeliefAndErrors) {
  loci_search_problem* p = nullptr;
  ASSERT_EQ(loci_search_problem_from_file(example().c_str(), &p), LOCI_OK);
  const size_t n = loci_search_problem_num_configurations(p);
  loci_search_state* s = nullptr;
  ASSERT_EQ(loci_search_state_new(p, &s), LOCI_OK);
  // All mass on the crate: the next action is the crate search in room2.
  std::vector<double> b(n + 1, 0.0);
  const loci::search::Problem ref = loci::search::Problem::fromFile(example());
  b[*ref.findConfiguration("book IN crate IN room2")] = 1.0;
  ASSERT_EQ(loci_search_state_set_belief(s, b.data(), b.size()), LOCI_OK) << loci_last_error();
  int has = 0;
  size_t a = 0;
  ASSERT_EQ(loci_search_next_action(s, LOCI_SEARCH_EQ8, 3, &has, &a), LOCI_OK);
  ASSERT_EQ(has, 1);
  EXPECT_EQ(std::string(loci_search_problem_action_id(p, a)), "crate, then book IN crate");
  b[0] = 0.5;  // sums to 1.5
  EXPECT_EQ(loci_search_state_set_belief(s, b.data(), b.size()), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(loci_last_error()).find("sum"), std::string::npos);
  EXPECT_EQ(loci_search_state_belief(s, b.data(), n), LOCI_ERR_INVALID_ARGUMENT);  // no room for absent
  EXPECT_EQ(loci_search_next_action(s, static_cast<loci_search_policy>(9), 3, &has, &a), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(loci_search_next_action(s, LOCI_SEARCH_EQ8, 0, &has, &a), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(loci_search_state_fail(s, 999), LOCI_ERR_INVALID_ARGUMENT);
  loci_search_state_free(s);
  loci_search_problem_free(p);

  loci_search_problem* bad = nullptr;
  EXPECT_EQ(loci_search_problem_from_json(R"({"target": "book"})", &bad), LOCI_ERR_DATA);
  EXPECT_NE(std::string(loci_last_error()).find("/start: required member missing"), std::string::npos) << loci_last_error();
  EXPECT_EQ(loci_search_problem_from_json("{", &bad), LOCI_ERR_FORMAT);
  EXPECT_EQ(loci_search_problem_from_file("/nonexistent/problem.json", &bad), LOCI_ERR_FORMAT);
  EXPECT_EQ(loci_search_problem_from_json(nullptr, &bad), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_TRUE(std::isnan(loci_search_plan_expected_cost(nullptr)));
  EXPECT_EQ(loci_search_state_stopped(nullptr), 0);
}

}  // namespace
