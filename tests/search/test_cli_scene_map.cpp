// `loci map run --scene AREA=FILE --query "..."` end to end on the shipped office example:
// the scene's detections in the report, the beliefs and P(query) equal to the library's
// on the same files, the text form, and usage errors (exit 2) against data errors (exit 1).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "kb/default/knowledge_base.h"
#include "kb/instance/instance_json.h"
#include "perception/perception_json.h"
#include "search/relation_query.h"
#include "search/scene_detections.h"
#include "tests/support/run_command.h"

namespace loci {
namespace {

using testing::runCommand;

const std::string kDir = std::string(LOCI_SOURCE_DIR) + "/examples/search/";
const std::string kKb = std::string(LOCI_SOURCE_DIR) + "/kb/default/conceptual-map.yaml";
const std::string kRun =
    testing::cli() + " map run --kb " + kKb + " --kb " + kDir + "landmarks.yaml --instances " + kDir + "office_map.json";

TEST(MapRunScenes, HelpListsSceneAndQuery) {
  const auto r = runCommand(testing::cli() + " map run --help");
  ASSERT_EQ(r.exitCode, 0);
  for (const char* opt : {"--scene", "--query", "--json"}) EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(MapRunScenes, JsonHasTheScenesDetectionsAndTheLibrarysAnswers) {
  const std::vector<std::string> queries{"book ON table IN 7", "book1 ON table1 IN 7", "book IN box ON table IN 12"};
  std::string args = " --scene 7=" + kDir + "office_scene_book.json --json";
  for (const std::string& q : queries) args += " --query '" + q + "'";
  const auto r = runCommand(kRun + args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);

  // The library on the same files.
  const KnowledgeBase kb = KnowledgeBase::load({kKb, kDir + "landmarks.yaml"});
  ConceptualMap map(kb.knowledge());
  map.applyAll(readInstanceFile(kDir + "office_map.json", &kb.knowledge()));
  const std::vector<PerceivedRoom> scenes{{"7", loadPerceptionFile(kDir + "office_scene_book.json"), "scene"}};
  const std::vector<SceneDetections> d = SceneDetections::of(map, scenes);
  map.applyAll(SceneDetections::updates(d));

  ASSERT_EQ(j["scenes"].size(), 1u);
  EXPECT_EQ(j["scenes"][0]["area"], d[0].area());
  EXPECT_EQ(j["scenes"][0]["place"], d[0].place());
  ASSERT_EQ(j["scenes"][0]["detections"].size(), d[0].detections().size());
  for (std::size_t i = 0; i < d[0].detections().size(); ++i) {
    EXPECT_EQ(j["scenes"][0]["detections"][i]["class"], d[0].detections()[i].objectClass);
    EXPECT_EQ(j["scenes"][0]["detections"][i]["count"], d[0].detections()[i].count);
  }
  EXPECT_EQ(j["update_ms"]["count"], 2);  // the instance file, then the scene
  for (const auto& area : j["areas"]) {
    const std::vector<double> belief = map.categoryBelief(area["id"].get<AreaId>());
    for (std::size_t c = 0; c < belief.size(); ++c)
      EXPECT_NEAR(area["category"][kb.knowledge().categories()[c]].get<double>(), belief[c], 1e-9);
  }
  ASSERT_EQ(j["queries"].size(), queries.size());
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const RelationAnswer a = RelationQuery::parse(queries[i]).probability(map, scenes);
    EXPECT_EQ(j["queries"][i]["query"], queries[i]);
    EXPECT_NEAR(j["queries"][i]["p"].get<double>(), a.probability, 1e-12) << queries[i];
    EXPECT_GT(a.probability, 0.0) << queries[i];
  }
  EXPECT_EQ(j["queries"][0]["target_object"], "book1");
  EXPECT_TRUE(j["queries"][2]["target_object"].is_null());  // area of place 12: no scene
}

TEST(MapRunScenes, TextShowsTheDetectionsAndTheProbability) {
  const auto r = runCommand(kRun + " --scene 7=" + kDir + "office_scene_book.json --query 'book ON table IN 7'");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("office_scene_book.json in area"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bookcase 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("P(book ON table IN 7) = "), std::string::npos) << r.out;
  // Without scenes and queries the command prints what it printed before: no scene lines.
  const auto plain = runCommand(kRun);
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_EQ(plain.out.find("scene "), std::string::npos) << plain.out;
}

TEST(MapRunScenes, MalformedOptionsAreUsageErrorsAndBadDataInputErrors) {
  const auto usage = [&](const std::string& args, const std::string& says) {
    const auto r = runCommand(kRun + " " + args);
    EXPECT_EQ(r.exitCode, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("loci: error:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  usage("--query 'book NEAR table IN 7'", "expected TARGET (ON|IN NAME)* IN ROOM");
  usage("--query 'book ON table'", "expected TARGET (ON|IN NAME)* IN ROOM");
  usage("--scene " + kDir + "office_scene.json", "expected ROOM=PERCEPTION.json");
  usage("--scene 7=", "expected ROOM=PERCEPTION.json");
  const auto data = [&](const std::string& args, const std::string& says) {
    const auto r = runCommand(kRun + " " + args);
    EXPECT_EQ(r.exitCode, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  data("--scene 99=" + kDir + "office_scene.json", "no room '99'");
  data("--scene 7=" + kDir + "office_scene.json --scene 8=" + kDir + "office_scene.json", "a second scene");
  data("--scene 7=" + kDir + "office_map.json", "office_map.json");  // not a perception document
  data("--query 'book ON table IN area99'", "no room 'area99'");
  data("--scene 7=" + kDir + "office_scene.json --query 'book ON sofa1 IN 7'", "'sofa1'");
}

}  // namespace
}  // namespace loci
