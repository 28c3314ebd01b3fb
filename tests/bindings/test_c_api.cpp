#include "bindings/c/loci.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace {

TEST(CApi, MarginalsMatchTheEngine) {
  loci::testing::RandomModels rm(11);
  const loci::FactorGraph ref = rm.tree(6);
  loci_graph* g = nullptr;
  ASSERT_EQ(loci_graph_new(&g), LOCI_OK);
  for (loci::VarId v = 0; v < ref.numVariables(); ++v)
    ASSERT_EQ(loci_graph_add_variable(g, ref.variable(v).name().c_str(), ref.variable(v).card(), nullptr, nullptr),
              LOCI_OK);
  for (const auto& f : ref.factors())
    ASSERT_EQ(loci_graph_add_factor(g, f.arity(), f.vars().data(), f.values().data(), f.size(), nullptr), LOCI_OK)
        << loci_last_error();
  const uint32_t clampVar = 2;
  const size_t clampState = 1;
  loci_result* r = nullptr;
  ASSERT_EQ(loci_infer(g, 1, &clampVar, &clampState, LOCI_METHOD_JUNCTION_TREE, 1, &r), LOCI_OK) << loci_last_error();
  loci::Evidence e;
  e.clamp(clampVar, clampState);
  const auto expected = loci::BruteForce().run(ref, e);
  for (loci::VarId v = 0; v < ref.numVariables(); ++v) {
    double m[8];
    ASSERT_EQ(loci_result_marginal(r, v, m, 8), LOCI_OK);
    for (size_t s = 0; s < ref.variable(v).card(); ++s) EXPECT_NEAR(m[s], expected.marginals[v][s], 1e-10);
  }
  double logZ = 0;
  ASSERT_EQ(loci_result_log_z(r, &logZ), 1);
  EXPECT_NEAR(logZ, *expected.logZ, 1e-10);
  size_t map[6];
  ASSERT_EQ(loci_result_map(r, map, 6), LOCI_OK);
  EXPECT_NEAR(ref.logScore(std::vector<size_t>(map, map + 6)) + 0.0, expected.map->logScore, 1e-9);
  loci_result_free(r);
  loci_graph_free(g);
}

TEST(CApi, ErrorsAreStatusCodesWithMessages) {
  loci_graph* g = nullptr;
  ASSERT_EQ(loci_graph_new(&g), LOCI_OK);
  const char* states[] = {"open", "closed"};
  uint32_t door = 0;
  ASSERT_EQ(loci_graph_add_variable(g, "door", 2, states, &door), LOCI_OK);
  EXPECT_EQ(loci_graph_add_variable(g, "door", 2, states, nullptr), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(loci_last_error()).find("already exists"), std::string::npos);
  const double values[] = {1.0, 0.0};
  ASSERT_EQ(loci_graph_add_factor(g, 1, &door, values, 2, nullptr), LOCI_OK);
  const double bad[] = {1.0};
  EXPECT_EQ(loci_graph_add_factor(g, 1, &door, bad, 1, nullptr), LOCI_ERR_INVALID_ARGUMENT);
  const size_t closed = 1;
  loci_result* r = nullptr;
  EXPECT_EQ(loci_infer(g, 1, &door, &closed, LOCI_METHOD_BRUTE_FORCE, 0, &r), LOCI_ERR_INCONSISTENT_EVIDENCE);
  EXPECT_NE(std::string(loci_last_error()).find("door=closed"), std::string::npos) << loci_last_error();
  EXPECT_EQ(r, nullptr);
  // A method no enumerator names (C passes any int) is refused, not undefined.
  EXPECT_EQ(loci_infer(g, 0, nullptr, nullptr, static_cast<loci_method>(9), 0, &r), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(loci_last_error()).find("unknown method 9"), std::string::npos) << loci_last_error();
  EXPECT_EQ(loci_infer(g, 0, nullptr, nullptr, LOCI_METHOD_MAX_ENUM, 0, &r), LOCI_ERR_INVALID_ARGUMENT);
  EXPECT_EQ(loci_graph_new(nullptr), LOCI_ERR_INVALID_ARGUMENT);
  loci_graph_free(g);
}

}  // namespace
