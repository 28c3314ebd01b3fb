// The exploration demo and the `loci map` commands: accuracy against a stated floor,
// outputs written, JSON keys, errors with exit code 1 naming the file or JSON path.
#include <gtest/gtest.h>

#include "tests/support/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sim/map_demo.h"
#include "tests/map/map_fixtures.h"
#include "tests/support/run_command.h"

namespace loci {
namespace {

namespace fs = std::filesystem;
using namespace maptest;

// The accuracy floors. Measured with `build/bench/bench_conceptual_map --accuracy-seeds=60`:
// min 0.688, median 0.875, mean 0.850 (docs/conceptual-map.md). Each floor sits below
// what those 60 seeds gave, so it is a property of the model and the simulator, not of
// one lucky seed; the test runs all 60 (half a second).
constexpr double kAccuracyFloor = 0.625;      // per seed: 10 of 16; the worst seed is 11 of 16
constexpr double kMeanAccuracyFloor = 0.80;   // over the 60 seeds (measured 0.850)
constexpr std::uint64_t kSeeds = 60;

TEST(MapDemo, AccuracyStaysAboveTheFloorOnSeveralSeeds) {
  const KnowledgeBase kb = MapDemo::knowledgeBase();
  const FloorPlan plan = MapDemo::floorPlan(kb.knowledge());
  const SensorModel sensors = MapDemo::sensors(kb.knowledge());
  double mean = 0;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    MapDemoParams p;
    p.seed = seed;
    const MapDemoResult r = MapDemo::run(kb.knowledge(), plan, sensors, p);
    ASSERT_TRUE(r.report.accuracy);
    EXPECT_GE(*r.report.accuracy, kAccuracyFloor) << "seed " << seed;
    mean += *r.report.accuracy / static_cast<double>(kSeeds);
    // Every room of the plan is explored and becomes one area with its truth.
    EXPECT_EQ(r.report.areas.size(), plan.rooms().size());
    EXPECT_EQ(r.report.updateMs.size(), plan.exploration().size());
    for (const AreaBelief& b : r.report.areas) {
      ASSERT_TRUE(b.truth && b.room);
      double sum = 0;
      for (double x : b.category) sum += x;
      EXPECT_NEAR(sum, 1.0, 1e-9);
    }
  }
  EXPECT_GE(mean, kMeanAccuracyFloor);
}

class MapCommand : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) { return tmp_.write(name, text); }
  loci::testing::TempDir tmp_{"loci-map"};
  const fs::path& dir_ = tmp_.path();
};

void expectReportKeys(const nlohmann::json& j, bool truth) {
  ASSERT_TRUE(j.contains("areas") && j["areas"].is_array() && !j["areas"].empty());
  for (const auto& a : j["areas"]) {
    EXPECT_TRUE(a.contains("id") && a["id"].is_number_integer());
    ASSERT_TRUE(a.contains("category") && a["category"].is_object());
    EXPECT_EQ(a["category"].size(), 11u);
    double sum = 0;
    for (const auto& [k, v] : a["category"].items()) sum += v.get<double>();
    EXPECT_NEAR(sum, 1.0, 1e-6);
    ASSERT_TRUE(a.contains("map") && a["map"].is_string());
    EXPECT_TRUE(a["category"].contains(a["map"].get<std::string>()));
    ASSERT_TRUE(a.contains("truth"));
    EXPECT_EQ(a["truth"].is_string(), truth);
    EXPECT_EQ(a["truth"].is_null(), !truth);
  }
  ASSERT_TRUE(j.contains("accuracy"));
  EXPECT_EQ(j["accuracy"].is_number(), truth);
  ASSERT_TRUE(j.contains("update_ms"));
  EXPECT_TRUE(j["update_ms"]["median"].is_number());
  EXPECT_TRUE(j["update_ms"]["max"].is_number());
}

TEST_F(MapCommand, HelpListsTheOptions) {
  const auto d = testing::runCommand(testing::cli() + " map demo --help");
  EXPECT_EQ(d.exitCode, 0);
  for (const char* opt : {"--seed", "--out", "--json"}) EXPECT_NE(d.out.find(opt), std::string::npos) << opt;
  const auto r = testing::runCommand(testing::cli() + " map run --help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* opt : {"--kb", "--instances", "--json"}) EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST_F(MapCommand, DemoJsonAndOutputs) {
  const fs::path out = dir_ / "demo";
  const auto r = testing::runCommand(testing::cli() + " map demo --seed 3 --json --out " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  expectReportKeys(j, true);
  EXPECT_EQ(j["areas"].size(), 16u);
  EXPECT_GE(j["accuracy"].get<double>(), kAccuracyFloor);
  EXPECT_TRUE(fs::file_size(out / "beliefs.png") > 1000);
  std::ifstream dot(out / "areas.dot");
  const std::string text((std::istreambuf_iterator<char>(dot)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("graph"), std::string::npos);
  EXPECT_NE(r.err.find("step"), std::string::npos);  // progress on stderr
  // The same seed gives the same run.
  const auto again = testing::runCommand(testing::cli() + " map demo --seed 3 --json");
  ASSERT_EQ(again.exitCode, 0);
  const nlohmann::json j2 = nlohmann::json::parse(again.out);
  EXPECT_EQ(j2["accuracy"], j["accuracy"]);
  EXPECT_EQ(j2["areas"][0]["category"], j["areas"][0]["category"]);
}

TEST_F(MapCommand, DemoTextNamesRoomsAndAccuracy) {
  const auto r = testing::runCommand(testing::cli() + " map demo --seed 2");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("accuracy:"), std::string::npos);
  EXPECT_NE(r.out.find("R14"), std::string::npos);
  EXPECT_NE(r.out.find("hallway"), std::string::npos);
}

const char* kInstances = R"({
  "places": [ {"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0, "door": true}, {"id": 3, "x": 2, "y": 0},
              {"id": 4, "x": 3, "y": 0} ],
  "edges": [ [1, 2], [2, 3], [3, 4] ],
  "observations": [
    {"place": 1, "property": "shape", "distribution": {"elongated": 0.7, "rectangular": 0.2, "square": 0.1}},
    {"place": 3, "property": "appearance", "label": "office", "confidence": 0.8}
  ],
  "detections": [ {"place": 3, "class": "computer", "count": 2}, {"place": 1, "class": "robot", "present": false} ]
})";

TEST_F(MapCommand, RunPrintsTheBeliefsOfAnInstanceFile) {
  const std::string inst = write("inst.json", kInstances);
  const std::string kbArgs = " --kb " + KnowledgeBase::defaultFile() + " " + root() + "/examples/map/site-example.yaml";
  const auto r = testing::runCommand(testing::cli() + " map run" + kbArgs + " --instances " + inst + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  expectReportKeys(j, false);
  EXPECT_EQ(j["areas"].size(), 2u);
  // The area with two computers: double office beats professor's office (site layer).
  for (const auto& a : j["areas"]) {
    if (a["objects"]["computer"]["present"].get<double>() > 0.9) {
      EXPECT_GT(a["category"]["doubleoffice"].get<double>(), a["category"]["professorsoffice"].get<double>());
    }
  }
  const auto text = testing::runCommand(testing::cli() + " map run" + kbArgs + " --instances " + inst);
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("MAP"), std::string::npos);
}

TEST_F(MapCommand, BadKnowledgeFileNamesTheFile) {
  const std::string bad = write("bad.yaml", "categories: [a, b]\nconnectivity: {a: {zzz: 1}}\n");
  const std::string inst = write("inst.json", kInstances);
  const auto r = testing::runCommand(testing::cli() + " map run --kb " + bad + " --instances " + inst);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("loci: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.yaml"), std::string::npos) << r.err;
  const auto missing = testing::runCommand(testing::cli() + " map run --kb " + (dir_ / "nope.yaml").string() +
                                           " --instances " + inst);
  EXPECT_EQ(missing.exitCode, 2);  // a missing input file named on the command line: usage (docs/cli.md)
  EXPECT_NE(missing.err.find("nope.yaml"), std::string::npos) << missing.err;
}

TEST_F(MapCommand, BadInstanceFileNamesTheFileAndJsonPath) {
  const std::string bad = write("inst.json", R"({"places": [{"id": 1, "x": 0, "y": 0}],
    "observations": [{"place": 1, "property": "appearance", "label": "garage", "confidence": 0.5}]})");
  const auto r = testing::runCommand(testing::cli() + " map run --kb " + KnowledgeBase::defaultFile() +
                                     " --instances " + bad);
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("inst.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/observations/0"), std::string::npos) << r.err;
  const std::string notJson = write("broken.json", "{ places: ");
  const auto r2 = testing::runCommand(testing::cli() + " map run --kb " + KnowledgeBase::defaultFile() +
                                      " --instances " + notJson);
  EXPECT_EQ(r2.exitCode, 1);
  EXPECT_NE(r2.err.find("broken.json"), std::string::npos) << r2.err;
}

}  // namespace
}  // namespace loci
