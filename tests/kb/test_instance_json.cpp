#include "kb/instance/instance_json.h"

#include <gtest/gtest.h>

#include "engine/base/error.h"
#include "kb/default/knowledge_base.h"
#include "kb/instance/map_state.h"

namespace loci {
namespace {

using Json = nlohmann::json;

const char* kGood = R"({
  "places": [ {"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0, "door": true}, {"id": 3, "x": 2, "y": 0} ],
  "edges": [ [1, 2], [2, 3] ],
  "observations": [
    {"place": 1, "property": "shape", "distribution": {"elongated": 0.7, "rectangular": 0.2, "square": 0.1}},
    {"place": 3, "property": "appearance", "label": "office", "confidence": 0.8}
  ],
  "detections": [ {"place": 3, "class": "computer", "count": 2}, {"place": 1, "class": "robot", "present": false} ]
})";

const DefaultKnowledge& knowledge() {
  static const KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  return kb.knowledge();
}

// The DataError path of reading `text` after replacing `from` by `to`.
std::string errorPath(const std::string& from, const std::string& to, const DefaultKnowledge* k = &knowledge()) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  s.replace(at, from.size(), to);
  try {
    readInstanceUpdates(Json::parse(s), k);
  } catch (const DataError& e) {
    return e.path();
  }
  return "(no error)";
}

TEST(InstanceJson, ReadsAndSegments) {
  const auto us = readInstanceUpdates(Json::parse(kGood), &knowledge());
  ASSERT_EQ(us.size(), 9u);
  MapState m(&knowledge());
  m.applyAll(us);
  ASSERT_EQ(m.segmentation().areas().size(), 2u);
  EXPECT_EQ(m.segmentation().links().size(), 1u);
  const AreaId right = *m.segmentation().areaOf(3);
  EXPECT_EQ(m.objectEvidence(right, "computer").totalCount, 2u);
  const auto e = m.propertyEvidence(right, knowledge().property("appearance"));
  ASSERT_EQ(e.factors.size(), 1u);
  EXPECT_NEAR(e.factors[0].likelihood[knowledge().property("appearance").valueIndexOrThrow("office")], 0.8, 1e-12);
  EXPECT_NEAR(e.factors[0].likelihood[0], 0.2 / 6, 1e-12);
}

TEST(InstanceJson, RoundTrips) {
  const InstanceKnowledge k = instanceFromUpdates(readInstanceUpdates(Json::parse(kGood), &knowledge()));
  const Json again = Json::parse(instanceToJson(k).dump());
  const InstanceKnowledge k2 = instanceFromUpdates(readInstanceUpdates(again, &knowledge()));
  EXPECT_TRUE(k.equals(k2));
}

TEST(InstanceJson, ErrorsNameTheJsonPath) {
  EXPECT_EQ(errorPath(R"({"id": 2, "x": 1)", R"({"id": 1, "x": 1)"), "/places/1/id");
  EXPECT_EQ(errorPath(R"("x": 2,)", R"("x": "two",)"), "/places/2/x");
  EXPECT_EQ(errorPath(R"({"id": 1, "x": 0, "y": 0})", R"({"id": -1, "x": 0, "y": 0})"), "/places/0/id");
  EXPECT_EQ(errorPath("[2, 3]", "[2, 7]"), "/edges/1/1");
  EXPECT_EQ(errorPath("[2, 3]", "[2]"), "/edges/1");
  EXPECT_EQ(errorPath(R"("square": 0.1)", R"("round": 0.1)"), "/observations/0/distribution/round");
  EXPECT_EQ(errorPath(R"("square": 0.1)", R"("square": 0.3)"), "/observations/0/distribution");
  EXPECT_EQ(errorPath(R"("square": 0.1)", R"("square": 1.5)"), "/observations/0/distribution/square");
  EXPECT_EQ(errorPath(R"("label": "office")", R"("label": "garage")"), "/observations/1/label");
  EXPECT_EQ(errorPath(R"("confidence": 0.8)", R"("confidence": 1.8)"), "/observations/1/confidence");
  EXPECT_EQ(errorPath(R"("property": "appearance")", R"("property": "colour")"), "/observations/1/property");
  EXPECT_EQ(errorPath(R"("label": "office", "confidence": 0.8)", R"("confidence": 0.8)"), "/observations/1");
  EXPECT_EQ(errorPath(R"("count": 2)", R"("count": -2)"), "/detections/0/count");
  EXPECT_EQ(errorPath(R"("count": 2)", R"("count": 1.5)"), "/detections/0/count");
  EXPECT_EQ(errorPath(R"("class": "robot")", R"("class": "unicorn")"), "/detections/1/class");
  EXPECT_EQ(errorPath(R"({"place": 3, "class": "computer")", R"({"place": 9, "class": "computer")"), "/detections/0/place");
  EXPECT_EQ(errorPath(R"("present": false)", R"("present": "no")"), "/detections/1/present");
  EXPECT_EQ(errorPath(R"("edges")", R"("edgez")"), "/edgez");
  // Without knowledge, names are not checked but numbers still are.
  EXPECT_EQ(errorPath(R"("class": "robot")", R"("class": "unicorn")", nullptr), "(no error)");
  EXPECT_EQ(errorPath(R"("square": 0.1)", R"("square": 0.3)", nullptr), "/observations/0/distribution");
  EXPECT_THROW(readInstanceFile("/nonexistent.json"), FormatError);
}

TEST(InstanceJson, AContinuationMayReferToKnownPlaces) {
  const InstanceKnowledge known = instanceFromUpdates(readInstanceUpdates(Json::parse(kGood), &knowledge()));
  const Json more = Json::parse(R"({"observations": [{"place": 3, "property": "size", "label": "small", "confidence": 0.7}],
                                    "edges": [[1, 4]], "places": [{"id": 4, "x": 0, "y": 1}]})");
  const auto us = readInstanceUpdates(more, &knowledge(), &known);
  ASSERT_EQ(us.size(), 3u);
  EXPECT_TRUE(std::holds_alternative<AddPlace>(us[0].get()));
  // Without the known places the same document names unknown ones.
  try {
    readInstanceUpdates(more, &knowledge());
    ADD_FAILURE() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), "/edges/0/0");
  }
  // A known id is not a new place.
  try {
    readInstanceUpdates(Json::parse(R"({"places": [{"id": 3, "x": 5, "y": 5}]})"), &knowledge(), &known);
    ADD_FAILURE() << "expected a DataError";
  } catch (const DataError& e) {
    EXPECT_EQ(e.path(), "/places/0/id");
    EXPECT_NE(std::string(e.what()).find("exists already"), std::string::npos) << e.what();
  }
  // Only a continuation may leave the places out.
  EXPECT_THROW(readInstanceUpdates(Json::parse(R"({"edges": []})"), &knowledge()), DataError);
  EXPECT_NO_THROW(readInstanceUpdates(Json::parse(R"({"edges": []})"), &knowledge(), &known));
}

// "doors" re-marks places: un-marking the door place 2 of kGood joins its two areas.
TEST(InstanceJson, DoorMarksUnmarkADoor) {
  const InstanceKnowledge known = instanceFromUpdates(readInstanceUpdates(Json::parse(kGood), &knowledge()));
  const auto us = readInstanceUpdates(Json::parse(R"({"doors": [{"place": 2, "door": false}]})"), &knowledge(), &known);
  ASSERT_EQ(us.size(), 1u);
  EXPECT_TRUE(us[0].equals(MarkDoor{2, false}));
  MapState m(&knowledge());
  m.applyAll(readInstanceUpdates(Json::parse(kGood), &knowledge()));
  ASSERT_EQ(m.segmentation().areas().size(), 2u);
  const MapChange c = m.applyAll(us);
  EXPECT_EQ(m.segmentation().areas().size(), 1u);
  EXPECT_EQ(c.merged.size(), 1u);
  EXPECT_TRUE(m.segmentation().areaOf(2).has_value());
  // In one file the marks follow the places: place 2, listed as a door, is none.
  std::string one = kGood;
  one.replace(one.find(R"("edges")"), 7, R"("doors": [{"place": 2, "door": false}], "edges")");
  MapState m2(&knowledge());
  m2.applyAll(readInstanceUpdates(Json::parse(one), &knowledge()));
  EXPECT_EQ(m2.segmentation().areas().size(), 1u);
  // Errors name the path.
  auto path = [&](const char* doc) {
    try {
      readInstanceUpdates(Json::parse(doc), &knowledge(), &known);
    } catch (const DataError& e) {
      return e.path();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(path(R"({"doors": [{"place": 9, "door": false}]})"), "/doors/0/place");
  EXPECT_EQ(path(R"({"doors": [{"place": 2, "door": "no"}]})"), "/doors/0/door");
  EXPECT_EQ(path(R"({"doors": [{"place": 2, "door": false, "colour": 1}]})"), "/doors/0/colour");
  EXPECT_EQ(path(R"({"doors": [{"place": 2}]})").rfind("/doors/0", 0), 0u);
}

}  // namespace
}  // namespace loci
