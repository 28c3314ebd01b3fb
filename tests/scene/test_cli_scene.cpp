// `loci scene`: the JSON keys of issue 4, the MAP in the JSON checked against the
// independent axiom evaluator, the text form, and the error paths.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/building_scenes.h"
#include "tests/support/run_command.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci {
namespace {

using testing::runCommand;

std::string example(const std::string& name) { return std::string(LOCI_SOURCE_DIR) + "/examples/scenes/" + name; }

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

// The world of the JSON's map values, with base objects from the scene file.
testing::AxiomWorld worldOf(const nlohmann::json& out, const nlohmann::json& scene) {
  std::map<std::string, std::size_t> index;
  testing::AxiomWorld w(scene["objects"].size());
  for (std::size_t i = 0; i < scene["objects"].size(); ++i) {
    index[scene["objects"][i]["id"]] = i;
    w.base[i] = scene["objects"][i].value("base", false);
  }
  for (const auto& r : out["relations"]) {
    if (!r["map"].get<bool>()) continue;
    const std::size_t x = index.at(r["args"][0]), y = index.at(r["args"][1]);
    const std::string rel = r["relation"];
    (rel == "On" ? w.on : rel == "In" ? w.in : w.ont)[x][y] = true;
  }
  return w;
}

TEST(CliScene, JsonHasTheKeysOfTheIssueAndAFeasibleMap) {
  for (const char* method : {"auto", "exact", "approximate"}) {
    for (const char* file : {"book_in_box_on_table.json", "observations_only.json", "desk.json"}) {
      const auto r = runCommand(testing::cli() + " scene " + example(file) + " --json --method " + method);
      ASSERT_EQ(r.exitCode, 0) << file << " " << method << ": " << r.err;
      const auto j = nlohmann::json::parse(r.out);
      const auto scene = nlohmann::json::parse(std::ifstream(example(file)));
      SCOPED_TRACE(std::string(file) + " " + method);
      ASSERT_TRUE(j.contains("method"));
      if (std::string(method) != "auto") {
        EXPECT_EQ(j["method"], method);
      }
      EXPECT_TRUE(j["method"] == "exact" || j["method"] == "approximate");
      ASSERT_TRUE(j["relations"].is_array());
      // One entry per grounded relation: On, In, On_t for each ordered pair with a
      // non-base first argument, except those between independent components (counted
      // as omitted: they carry no variable).
      std::size_t n = scene["objects"].size(), m = 0;
      for (const auto& o : scene["objects"]) m += o.value("base", false) ? 0 : 1;
      const auto omitted = j["grounding"]["omitted_relations"].get<std::size_t>();
      EXPECT_EQ(j["relations"].size() + omitted, 3 * m * (n - 1));
      EXPECT_EQ(omitted > 0, j["grounding"]["components"].get<std::size_t>() > 1);
      for (const auto& rel : j["relations"]) {
        ASSERT_TRUE(rel.contains("relation") && rel.contains("args") && rel.contains("perceived") &&
                    rel.contains("marginal") && rel.contains("map"));
        EXPECT_EQ(rel["args"].size(), 2u);
        EXPECT_TRUE(rel["perceived"].is_null() || rel["perceived"].is_number());
        if (rel["relation"] == "On_t") {
          EXPECT_TRUE(rel["perceived"].is_null());
        }
        EXPECT_GE(rel["marginal"].get<double>(), 0.0);
        EXPECT_LE(rel["marginal"].get<double>(), 1.0);
        EXPECT_TRUE(rel["map"].is_boolean());
      }
      ASSERT_TRUE(j["description"].is_array());
      ASSERT_TRUE(j["map_log_probability"].is_number());
      EXPECT_LE(j["map_log_probability"].get<double>(), 1e-9);
      EXPECT_TRUE(j["feasible"].get<bool>());
      EXPECT_TRUE(j["converged"].is_boolean());
      const auto violations = testing::checkSpatialAxioms(worldOf(j, scene));
      EXPECT_TRUE(violations.empty()) << violations.front().describe();
    }
  }
}

// Building scale (issue 11): 300 objects on tables and shelves, split into components;
// the MAP satisfies the axioms and every non-base object rests on what it was built on.
TEST(CliScene, BuildingScaleSceneIsSplitIntoComponents) {
  const auto built = testing::buildingScene(300);
  const std::string file = writeTemp("loci_cli_scene_building_300.json", built.perception.dump());
  const auto r = runCommand(testing::cli() + " scene " + file + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["method"], "exact");
  EXPECT_TRUE(j["feasible"].get<bool>());
  EXPECT_GT(j["grounding"]["components"].get<std::size_t>(), 50u);
  std::size_t m = 0;
  for (const auto& o : built.perception["objects"]) m += o.value("base", false) ? 0 : 1;
  EXPECT_EQ(j["relations"].size() + j["grounding"]["omitted_relations"].get<std::size_t>(), 3 * m * (300 - 1));
  const auto violations = testing::checkSpatialAxioms(worldOf(j, built.perception));
  EXPECT_TRUE(violations.empty()) << (violations.empty() ? "" : violations.front().describe());
  std::map<std::string, std::string> on;
  for (const auto& rel : j["relations"])
    if (rel["relation"] == "On" && rel["map"].get<bool>()) on[rel["args"][0]] = rel["args"][1];
  for (std::size_t k = 0; k < built.ids.size(); ++k)
    if (!built.support[k].empty()) {
      EXPECT_EQ(on[built.ids[k]], built.support[k]) << built.ids[k];
    }
  const auto text = runCommand(testing::cli() + " scene " + file);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("independent components"), std::string::npos);
}

TEST(CliScene, TextShowsTheDescriptionAndATable) {
  const auto r = runCommand(testing::cli() + " scene " + example("book_in_box_on_table.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("book in box"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("box on table"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("On_t(book, table)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("method: exact"), std::string::npos) << r.out;
}

TEST(CliScene, BadSceneFileGivesExitOneWithTheJsonPath) {
  const std::string bad = writeTemp("loci_scene_bad.json", R"({"objects": [{"id": "A"}, {"id": "B", "base": true}],
      "observations": [{"relation": "On", "args": ["A", "B"], "p": 1.5}]})");
  auto r = runCommand(testing::cli() + " scene " + bad + " --json");
  EXPECT_EQ(r.exitCode, 1);
  // Under --json the error is one JSON object on stderr (docs/cli.md).
  EXPECT_NE(r.err.find(R"("kind":"data")"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(R"("path":"/observations/0/p")"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "nothing half-computed on stdout";

  const std::string noBase = writeTemp("loci_scene_nobase.json", R"({"objects": [{"id": "A"}, {"id": "B"}]})");
  r = runCommand(testing::cli() + " scene " + noBase);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error: /objects: "), std::string::npos) << r.err;

  // A missing input file named on the command line is a usage error (docs/cli.md).
  r = runCommand(testing::cli() + " scene /nonexistent/scene.json");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("loci: error:"), std::string::npos) << r.err;

  r = runCommand(testing::cli() + " scene " + example("mug_on_table.json") + " --method sideways");
  EXPECT_NE(r.exitCode, 0);
  std::filesystem::remove(bad);
  std::filesystem::remove(noBase);
}

TEST(CliScene, HelpDescribesTheOptions) {
  const auto r = runCommand(testing::cli() + " scene --help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("--method"), std::string::npos);
  EXPECT_NE(r.out.find("--json"), std::string::npos);
}

}  // namespace
}  // namespace loci
