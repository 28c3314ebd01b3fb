// The perception JSON reader: the shipped examples parse, and every kind of invalid
// input is rejected with a DataError naming the exact JSON path.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>

#include <nlohmann/json.hpp>

#include "engine/base/error.h"
#include "perception/perception_json.h"

namespace loci {
namespace {

using nlohmann::json;

json valid() {
  return json::parse(R"({
    "objects": [
      { "id": "A", "class": "book",
        "geometry": { "type": "box", "size": [0.2, 0.15, 0.03] },
        "pose": { "position": [0, 0, 0.74], "orientation": [1, 0, 0, 0] } },
      { "id": "B", "class": "box",
        "geometry": { "type": "compound", "parts": [
          { "type": "box", "size": [0.4, 0.3, 0.01], "position": [0, 0, 0.005] },
          { "type": "convex", "vertices": [[0,0,0],[0.1,0,0],[0,0.1,0],[0,0,0.1]] } ] },
        "pose": { "position": [0, 0, 0.725] } },
      { "id": "C", "class": "table", "base": true,
        "geometry": { "type": "convex", "vertices": [[0,0,0],[1,0,0],[0,1,0],[0,0,1],[1,1,1]] },
        "pose": { "position": [0, 0, 0.7], "orientation": [0.70710678, 0, 0, 0.70710678] } }
    ],
    "observations": [ { "relation": "On", "args": ["A", "B"], "p": 0.925 } ] })");
}

// The DataError path thrown for doc, or "" if it parses.
std::string errorPath(const json& doc) {
  try {
    parsePerception(doc);
  } catch (const DataError& e) {
    return e.path();
  }
  return "";
}

TEST(PerceptionJson, ParsesAValidDocument) {
  const Scene s = parsePerception(valid());
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_EQ(s.objects[0].id, "A");
  EXPECT_EQ(s.objects[0].objectClass, "book");
  EXPECT_FALSE(s.objects[0].base);
  EXPECT_TRUE(s.objects[2].base);
  EXPECT_EQ(s.objects[0].geometry->type, GeometryType::Box);
  EXPECT_EQ(s.objects[1].geometry->type, GeometryType::Compound);
  EXPECT_EQ(s.objects[1].geometry->parts.size(), 2u);
  EXPECT_EQ(s.objects[1].geometry->parts[0].size(), 8u);          // box part as corners
  EXPECT_NEAR(s.objects[1].geometry->parts[0][0].z(), 0.0, 1e-12);  // offset by its position
  EXPECT_TRUE(s.objects[1].pose->orientation.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_NEAR(s.objects[2].pose->orientation.norm(), 1.0, 1e-15);  // normalised
  ASSERT_EQ(s.observations.size(), 1u);
  EXPECT_EQ(s.observations[0].relation, SpatialRelation::On);
  EXPECT_EQ(s.observations[0].trajector, 0u);
  EXPECT_EQ(s.observations[0].landmark, 1u);
  EXPECT_DOUBLE_EQ(s.observations[0].p, 0.925);
  EXPECT_TRUE(s.equals(parsePerceptionText(valid().dump())));
}

TEST(PerceptionJson, ShippedExamplesParse) {
  const std::filesystem::path dir = std::filesystem::path(LOCI_SOURCE_DIR) / "examples" / "scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    EXPECT_NO_THROW(loadPerceptionFile(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 6);
}

TEST(PerceptionJson, GeometryAndObservationsAreOptional) {
  const Scene s = parsePerceptionText(R"({"objects": [{"id": "A"}, {"id": "B", "base": true}]})");
  EXPECT_FALSE(s.objects[0].geometry.has_value());
  EXPECT_TRUE(s.observations.empty());
}

struct BadCase {
  const char* name;
  std::function<void(json&)> edit;
  const char* path;
};

TEST(PerceptionJson, RejectsInvalidInputNamingThePath) {
  const std::vector<BadCase> cases = {
      {"root not an object", [](json& d) { d = json::array(); }, "/"},
      {"objects missing", [](json& d) { d.erase("objects"); }, "/objects"},
      {"objects not an array", [](json& d) { d["objects"] = 3; }, "/objects"},
      {"unknown top-level key", [](json& d) { d["object"] = 1; }, "/object"},
      {"missing id", [](json& d) { d["objects"][1].erase("id"); }, "/objects/1/id"},
      {"id not a string", [](json& d) { d["objects"][1]["id"] = 7; }, "/objects/1/id"},
      {"duplicate id", [](json& d) { d["objects"][2]["id"] = "A"; }, "/objects/2/id"},
      {"base not a boolean", [](json& d) { d["objects"][0]["base"] = "yes"; }, "/objects/0/base"},
      {"unknown object key", [](json& d) { d["objects"][0]["colour"] = "red"; }, "/objects/0/colour"},
      {"unknown geometry type", [](json& d) { d["objects"][0]["geometry"]["type"] = "sphere"; }, "/objects/0/geometry/type"},
      {"zero box edge", [](json& d) { d["objects"][0]["geometry"]["size"][1] = 0; }, "/objects/0/geometry/size/1"},
      {"negative box edge", [](json& d) { d["objects"][0]["geometry"]["size"][2] = -0.1; }, "/objects/0/geometry/size/2"},
      {"box size wrong length", [](json& d) { d["objects"][0]["geometry"]["size"] = {1, 2}; }, "/objects/0/geometry/size"},
      {"box size not numbers", [](json& d) { d["objects"][0]["geometry"]["size"][0] = "1"; }, "/objects/0/geometry/size/0"},
      {"coplanar vertices",
       [](json& d) { d["objects"][2]["geometry"]["vertices"] = json::parse("[[0,0,0],[1,0,0],[0,1,0],[1,1,0],[2,3,0]]"); },
       "/objects/2/geometry/vertices"},
      {"coplanar vertices on a tilted plane",
       [](json& d) {
         d["objects"][2]["geometry"]["vertices"] =
             json::parse("[[1,0,0],[0,1,0],[0,0,1],[0.5,0.5,0],[0.2,0.3,0.5],[0.6,0.1,0.3]]");
       },
       "/objects/2/geometry/vertices"},
      {"box too thin to have volume", [](json& d) { d["objects"][0]["geometry"]["size"] = {1.0, 1.0, 1e-9}; }, "/objects/0/geometry/size"},
      {"three vertices",
       [](json& d) { d["objects"][2]["geometry"]["vertices"] = json::parse("[[0,0,0],[1,0,0],[0,1,0]]"); },
       "/objects/2/geometry/vertices"},
      {"vertex of two numbers", [](json& d) { d["objects"][2]["geometry"]["vertices"][3] = {1, 2}; }, "/objects/2/geometry/vertices/3"},
      {"vertex coordinate null", [](json& d) { d["objects"][2]["geometry"]["vertices"][1][2] = nullptr; }, "/objects/2/geometry/vertices/1/2"},
      {"compound part degenerate",
       [](json& d) { d["objects"][1]["geometry"]["parts"][1]["vertices"] = json::parse("[[0,0,0],[1,0,0],[2,0,0],[3,0,0]]"); },
       "/objects/1/geometry/parts/1/vertices"},
      {"compound box part flat", [](json& d) { d["objects"][1]["geometry"]["parts"][0]["size"][2] = 0; }, "/objects/1/geometry/parts/0/size/2"},
      {"compound part type", [](json& d) { d["objects"][1]["geometry"]["parts"][1]["type"] = "mesh"; }, "/objects/1/geometry/parts/1/type"},
      {"compound without parts", [](json& d) { d["objects"][1]["geometry"]["parts"] = json::array(); }, "/objects/1/geometry/parts"},
      {"geometry without pose", [](json& d) { d["objects"][0].erase("pose"); }, "/objects/0/pose"},
      {"position missing", [](json& d) { d["objects"][0]["pose"].erase("position"); }, "/objects/0/pose/position"},
      {"quaternion too long", [](json& d) { d["objects"][0]["pose"]["orientation"] = {2, 0, 0, 0}; }, "/objects/0/pose/orientation"},
      {"quaternion too short", [](json& d) { d["objects"][0]["pose"]["orientation"] = {0.5, 0.5, 0, 0}; }, "/objects/0/pose/orientation"},
      {"quaternion three values", [](json& d) { d["objects"][0]["pose"]["orientation"] = {1, 0, 0}; }, "/objects/0/pose/orientation"},
      {"unknown relation", [](json& d) { d["observations"][0]["relation"] = "Under"; }, "/observations/0/relation"},
      {"On_t is not observable", [](json& d) { d["observations"][0]["relation"] = "On_t"; }, "/observations/0/relation"},
      {"unknown object", [](json& d) { d["observations"][0]["args"][1] = "Z"; }, "/observations/0/args/1"},
      {"equal arguments", [](json& d) { d["observations"][0]["args"][1] = "A"; }, "/observations/0/args/1"},
      {"base first argument", [](json& d) { d["observations"][0]["args"] = {"C", "A"}; }, "/observations/0/args/0"},
      {"one argument", [](json& d) { d["observations"][0]["args"] = {"A"}; }, "/observations/0/args"},
      {"p above 1", [](json& d) { d["observations"][0]["p"] = 1.5; }, "/observations/0/p"},
      {"p below 0", [](json& d) { d["observations"][0]["p"] = -0.01; }, "/observations/0/p"},
      {"p NaN", [](json& d) { d["observations"][0]["p"] = std::nan(""); }, "/observations/0/p"},
      {"p a string", [](json& d) { d["observations"][0]["p"] = "high"; }, "/observations/0/p"},
      {"p missing", [](json& d) { d["observations"][0].erase("p"); }, "/observations/0/p"},
      {"duplicate observation", [](json& d) { d["observations"].push_back(d["observations"][0]); }, "/observations/1"},
      {"observations not an array", [](json& d) { d["observations"] = json::object(); }, "/observations"},
  };
  for (const auto& c : cases) {
    json doc = valid();
    c.edit(doc);
    EXPECT_EQ(errorPath(doc), c.path) << c.name;
  }
}

TEST(PerceptionJson, QuaternionNearUnitIsNormalised) {
  json doc = valid();
  doc["objects"][0]["pose"]["orientation"] = {1.005, 0, 0, 0};
  const Scene s = parsePerception(doc);
  EXPECT_NEAR(s.objects[0].pose->orientation.w(), 1.0, 1e-15);
}

TEST(PerceptionJson, SyntaxErrorNamesFileAndLine) {
  const auto path = std::filesystem::temp_directory_path() / "loci_bad_perception.json";
  {
    std::ofstream out(path);
    out << "{\n  \"objects\": [\n    { \"id\": \"A\" },,\n  ]\n}\n";
  }
  try {
    loadPerceptionFile(path.string());
    FAIL() << "no error";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3u);
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace loci
