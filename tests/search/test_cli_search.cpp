// `loci search plan` and `loci search simulate` end to end: their JSON agrees with the
// library, bad input gives a readable error and exit code 1.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "search/planner.h"
#include "search/problem.h"
#include "search/simulation.h"
#include "tests/search/planner_fixtures.h"
#include "tests/support/png_inspect.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci::search {
namespace {

using loci::testing::cli;
using loci::testing::runCommand;

std::string example() { return std::string(LOCI_SOURCE_DIR) + "/examples/search/book_two_rooms.json"; }

TEST(SearchCommand, HelpListsTheOptions) {
  const auto plan = runCommand(cli() + " search plan --help");
  EXPECT_EQ(plan.exitCode, 0);
  for (const char* opt : {"--policy", "--depth", "--json"}) EXPECT_NE(plan.out.find(opt), std::string::npos) << opt;
  const auto sim = runCommand(cli() + " search simulate --help");
  EXPECT_EQ(sim.exitCode, 0);
  for (const char* opt : {"--rooms", "--distributions", "--max-depth", "--seed", "--json", "--png", "--exhaustive-depth"})
    EXPECT_NE(sim.out.find(opt), std::string::npos) << opt;
  EXPECT_EQ(runCommand(cli() + " search --help").exitCode, 0);
}

TEST(SearchCommand, PlanJsonIsTheLibraryPlan) {
  const Problem problem = Problem::fromFile(example());
  for (Policy policy : kPolicies)
    for (std::size_t depth : {1, 2}) {
      const auto r = runCommand(cli() + " search plan " + example() + " --policy " + toString(policy) + " --depth " +
                                std::to_string(depth) + " --json");
      ASSERT_EQ(r.exitCode, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      const Plan want = Planner({policy, depth}).plan(problem);
      EXPECT_EQ(j["policy"], toString(policy));
      EXPECT_EQ(j["depth"], depth);
      ASSERT_EQ(j["sequence"].size(), want.sequence.size());
      for (std::size_t k = 0; k < want.sequence.size(); ++k)
        EXPECT_EQ(j["sequence"][k], problem.action(want.sequence[k]).id);
      EXPECT_NEAR(j["expected_cost"].get<double>(), want.cost.expectedCost, 1e-9 * want.cost.expectedCost);
      EXPECT_GE(j["ms_per_action"].get<double>(), 0.0);
      EXPECT_EQ(j["stop"], toString(want.cost.stop));
    }
}

TEST(SearchCommand, PlanTableAndPolicyNames) {
  const auto r = runCommand(cli() + " search plan " + example() + " --policy EQ9 --depth 2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("policy eq9, depth 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crate, then book IN crate"), std::string::npos);
  const auto bad = runCommand(cli() + " search plan " + example() + " --policy eq10");
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("eq10"), std::string::npos) << bad.err;
  EXPECT_NE(runCommand(cli() + " search plan " + example() + " --depth 0").exitCode, 0);
}

TEST(SearchCommand, MalformedProblemNamesFileAndPath) {
  loci::testing::TempDir dir("loci-search-cli");
  nlohmann::json doc = searchtest::issueProblem();
  doc["actions"][1]["cost_failure"] = -4.0;
  const std::string path = dir.write("bad.json", doc.dump());
  const auto r = runCommand(cli() + " search plan " + path);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error: " + path + ": /actions/1/cost_failure"), std::string::npos) << r.err;
  const auto missing = runCommand(cli() + " search plan " + (dir.path() / "none.json").string());
  EXPECT_EQ(missing.exitCode, 2);  // a missing input file named on the command line: usage (docs/cli.md)
  EXPECT_NE(missing.err.find("no such file"), std::string::npos) << missing.err;
}

TEST(SearchCommand, SimulateJsonAndFigure) {
  loci::testing::TempDir dir("loci-search-sim");
  const std::string png = (dir.path() / "fig1.png").string();
  const auto r = runCommand(cli() + " search simulate --rooms 2 --distributions 3 --max-depth 3 --exhaustive-depth 2 " +
                            "--seed 4 --json --png " + png);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  SimulationParams p;
  p.rooms = 2;
  p.distributions = 3;
  p.maxDepth = 3;
  p.exhaustiveMaxDepth = 2;
  p.seed = 4;
  const SimulationResult want = Simulation::run(p);
  ASSERT_EQ(j["rows"].size(), want.rows.size());
  for (std::size_t i = 0; i < want.rows.size(); ++i) {
    EXPECT_EQ(j["rows"][i]["policy"], toString(want.rows[i].policy));
    EXPECT_EQ(j["rows"][i]["depth"], want.rows[i].depth);
    EXPECT_NEAR(j["rows"][i]["mean"].get<double>(), want.rows[i].mean, 1e-9 * want.rows[i].mean);
    EXPECT_NEAR(j["rows"][i]["std"].get<double>(), want.rows[i].stddev, 1e-9 * want.rows[i].mean);
  }
  EXPECT_EQ(j["png"], png);
  const loci::testing::PngInfo info = loci::testing::inspectPng(png);
  EXPECT_TRUE(info.valid);
  EXPECT_GT(info.width, 300u);
  const auto text = runCommand(cli() + " search simulate --rooms 1 --distributions 2 --max-depth 2");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("exhaustive"), std::string::npos);
}

}  // namespace
}  // namespace loci::search
