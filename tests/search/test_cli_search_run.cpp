// `loci search problem` and `loci search run` end to end on the shipped office example:
// the derived problem is a valid explicit problem, an episode's JSON is consistent with
// itself (views counted, beliefs normalised, the stop reason), the episode table adds up
// and repeats with its seed, and bad input exits 1 with a message.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "search/problem.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci::search {
namespace {

using loci::testing::cli;
using loci::testing::runCommand;

// The README tour's coarse settings (about 2 s a run).
std::string officeArgs(const std::string& plan) {
  const std::string ex = std::string(LOCI_SOURCE_DIR) + "/examples/search/";
  return " --kb " + std::string(LOCI_SOURCE_DIR) + "/kb/default/conceptual-map.yaml --kb " + ex + "landmarks.yaml " +
         plan + " --target book --scene 7=" + ex + "office_scene.json --no-placeholders --views 40 --cell 0.2";
}

std::string runArgs() {
  return officeArgs("--plan " + std::string(LOCI_SOURCE_DIR) + "/examples/search/office_plan.json");
}

TEST(SearchRunCommand, HelpListsTheOptions) {
  const auto r = runCommand(cli() + " search run --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* opt : {"--plan", "--target", "--scene", "--episodes", "--configuration", "--policy", "--json"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  EXPECT_EQ(runCommand(cli() + " search problem --help").exitCode, 0);
}

TEST(SearchRunCommand, TheDerivedProblemIsAValidExplicitProblem) {
  loci::testing::TempDir dir("loci-search-run");
  const std::string map = "--map " + std::string(LOCI_SOURCE_DIR) + "/examples/search/office_map.json";
  const auto r = runCommand(cli() + " search problem" + officeArgs(map) + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Problem p = Problem::fromJsonText(r.out, "derived");  // validates: sums, ids, costs
  EXPECT_EQ(p.data().target, "book");
  EXPECT_FALSE(p.data().actions.empty());
  const auto plan = runCommand(cli() + " search plan " + dir.write("office.json", r.out) + " --json");
  ASSERT_EQ(plan.exitCode, 0) << plan.err;
  EXPECT_FALSE(nlohmann::json::parse(plan.out)["sequence"].empty());
}

TEST(SearchRunCommand, AnEpisodeIsConsistentWithItself) {
  const auto r = runCommand(cli() + " search run" + runArgs() + " --configuration 'book IN crate IN area2' --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["placement"]["configuration"], "book IN crate IN area2");
  EXPECT_EQ(j["placement"]["room"], "area2");
  std::size_t views = 0;
  bool anySuccess = false;
  for (const auto& a : j["actions"]) {
    views += a["views"].size();
    anySuccess = anySuccess || a["success"].get<bool>();
    double sum = 0;
    for (const auto& [room, p] : a["belief"].items()) sum += p.get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-9) << a["action"];
    const double s = a["success_probability"];
    EXPECT_GE(s, 0.0);
    EXPECT_LE(s, 1.0);
  }
  EXPECT_EQ(j["views"].get<std::size_t>(), views);
  EXPECT_EQ(j["success"].get<bool>(), anySuccess);
  if (anySuccess) {
    EXPECT_EQ(j["stop"], "found");
  }
}

TEST(SearchRunCommand, TheEpisodeTableAddsUpAndRepeats) {
  const std::string cmd = cli() + " search run" + runArgs() + " --episodes 4 --seed 5 --json";
  const auto r = runCommand(cmd);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["episodes"], 4);
  std::size_t frequency = 0, success = 0;
  for (const auto& row : j["rows"]) {
    EXPECT_LE(row["success"].get<std::size_t>(), row["frequency"].get<std::size_t>());
    frequency += row["frequency"].get<std::size_t>();
    success += row["success"].get<std::size_t>();
  }
  EXPECT_EQ(frequency, 4u);
  EXPECT_EQ(j["overall"]["frequency"].get<std::size_t>(), 4u);
  EXPECT_EQ(j["overall"]["success"].get<std::size_t>(), success);
  EXPECT_EQ(runCommand(cmd).out, r.out);
}

TEST(SearchRunCommand, BadInputExitsOneWithAMessage) {
  const auto r = runCommand(cli() + " search run" + runArgs() + " --configuration 'book ON nothing IN area9'");
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("book ON nothing IN area9"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loci::search
