// Property variables per place: the observations of n places of one area are n
// independent factors on the area's category (each summed over its own place's
// property), so category evidence accumulates with n, while observations repeated at
// one place fall on one variable and saturate. Checked against the model's posterior
// written out here from the knowledge's tables, and against the junction tree on the
// full graph. Un-marking a door joins the areas on its sides, from C++ and from the
// instance JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <vector>

#include "engine/base/error.h"
#include "engine/exact/junction_tree.h"
#include "kb/instance/instance_json.h"
#include "map/conceptual_map.h"
#include "tests/map/map_fixtures.h"

namespace loci {
namespace {

using namespace maptest;

constexpr double kConfidence = 0.8;

// The label likelihood of docs/map-instances-json.md: c at the label, (1 - c)/(K - 1) elsewhere.
double labelLikelihood(std::size_t x, std::size_t label, std::size_t numValues) {
  return x == label ? kConfidence : (1.0 - kConfidence) / static_cast<double>(numValues - 1);
}

// P(category) of an isolated area from the model: the category has no prior of its
// own, each place contributes sum_x p(x | c) f_i(x), and `perPlace` observations of
// the same value at one place multiply on that place's variable: f = f1^perPlace.
std::vector<double> modelPosterior(const DefaultKnowledge& k, std::size_t places, std::size_t perPlace) {
  const PropertyModel& app = k.property("appearance");
  const std::size_t kitchen = app.valueIndexOrThrow("kitchen");
  std::vector<double> post(k.numCategories());
  double total = 0.0;
  for (std::size_t c = 0; c < post.size(); ++c) {
    double m = 0.0;
    for (std::size_t x = 0; x < app.numValues(); ++x)
      m += app.p(x, c) * std::pow(labelLikelihood(x, kitchen, app.numValues()), static_cast<double>(perPlace));
    post[c] = std::pow(m, static_cast<double>(places));
    total += post[c];
  }
  for (double& p : post) p /= total;
  return post;
}

// One area of `places` places in a row, `perPlace` kitchen-like appearance labels at each.
ConceptualMap kitchenArea(const DefaultKnowledge& k, std::size_t places, std::size_t perPlace) {
  ConceptualMap m(k);
  std::vector<InstanceUpdate> us = {place(1, 0, 0)};
  for (PlaceId p = 2; p <= places; ++p) us.push_back(placeFrom(p, p - 1));
  for (PlaceId p = 1; p <= places; ++p)
    for (std::size_t i = 0; i < perPlace; ++i) us.push_back(label(p, "appearance", "kitchen", kConfidence));
  m.applyAll(us);
  return m;
}

void expectBeliefs(const ConceptualMap& m, const std::vector<double>& want) {
  ASSERT_EQ(m.areas().size(), 1u);
  const std::vector<double> got = m.categoryBelief(m.areas()[0]);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t c = 0; c < want.size(); ++c) EXPECT_NEAR(got[c], want[c], 1e-9) << c;
  // The full graph (one appearance variable per place) by the junction tree.
  const InferenceResult exact = JunctionTree().run(m.graph().graph());
  const std::vector<double>& jt = exact.marginals[m.graph().categoryVar(m.areas()[0])];
  for (std::size_t c = 0; c < want.size(); ++c) EXPECT_NEAR(jt[c], want[c], 1e-9) << c;
}

TEST(PlaceProperties, EvidenceFromNPlacesAccumulates) {
  const KnowledgeBase kb = defaultKb();
  const DefaultKnowledge& k = kb.knowledge();
  const std::size_t kitchen = k.categoryIndexOrThrow("kitchen");
  std::vector<double> pKitchen;
  for (std::size_t n : {1u, 5u, 20u}) {
    const ConceptualMap m = kitchenArea(k, n, 1);
    const std::vector<double> want = modelPosterior(k, n, 1);
    SCOPED_TRACE(n);
    expectBeliefs(m, want);
    EXPECT_EQ(m.graph().graph().numVariables(), 1 + 3 * n + k.objectClasses().size());
    pKitchen.push_back(m.categoryBelief(m.areas()[0])[kitchen]);
  }
  // The old model (one appearance variable per area) held P(kitchen) at its
  // one-certain-observation value whatever n: the per-place evidence passes it.
  const std::vector<double> oneVariable = modelPosterior(k, 1, 200);
  std::cout << "P(kitchen) with 1, 5, 20 kitchen-like places: " << pKitchen[0] << ", " << pKitchen[1] << ", "
            << pKitchen[2] << "; one variable per area, certain: " << oneVariable[kitchen] << "\n";
  EXPECT_GT(pKitchen[1], pKitchen[0] + 0.05);
  EXPECT_GT(pKitchen[2], pKitchen[1]);
  EXPECT_GT(pKitchen[1], oneVariable[kitchen] + 0.1);
  EXPECT_GT(pKitchen[2], 0.999);
}

TEST(PlaceProperties, ObservationsAtOnePlaceFallOnOneVariable) {
  const KnowledgeBase kb = defaultKb();
  const DefaultKnowledge& k = kb.knowledge();
  for (std::size_t perPlace : {2u, 5u}) {
    SCOPED_TRACE(perPlace);
    expectBeliefs(kitchenArea(k, 1, perPlace), modelPosterior(k, 1, perPlace));
    expectBeliefs(kitchenArea(k, 3, perPlace), modelPosterior(k, 3, perPlace));
  }
}

TEST(PlaceProperties, PlaceBeliefsEqualTheJunctionTree) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  ConceptualMap m(k);
  m.applyAll({place(1, 0, 0), placeFrom(2, 1), placeFrom(3, 2, true), placeFrom(4, 3), placeFrom(5, 4),
              label(1, "appearance", "kitchen", 0.7), label(1, "shape", "square", 0.6),
              label(4, "appearance", "hallway", 0.8), count(5, "computer", 1)});
  const InferenceResult exact = JunctionTree().run(m.graph().graph());
  for (PlaceId p : {1u, 2u, 4u, 5u})
    for (std::size_t i = 0; i < k.properties().size(); ++i) {
      const std::string& name = k.properties()[i].name();
      const std::vector<double> got = m.propertyBelief(p, name);
      const std::vector<double>& want = exact.marginals[m.graph().propertyVar(p, i)];
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t x = 0; x < got.size(); ++x) EXPECT_NEAR(got[x], want[x], 1e-8) << p << " " << name;
    }
  // Places 2 and 5 have no property observation of their own: their beliefs come from
  // their area's category alone, and equal the junction tree's too.
  EXPECT_THROW(m.propertyBelief(3, "shape"), InvalidArgument);  // a door: in no area
  EXPECT_THROW(m.propertyBelief(9, "shape"), InvalidArgument);
}

// Area {1,2} -door 3- {4,5}, an observation at the door place.
std::vector<InstanceUpdate> twoRoomsAndADoor() {
  return {place(1, 0, 0),  placeFrom(2, 1), placeFrom(3, 2, true), placeFrom(4, 3), placeFrom(5, 4),
          label(2, "appearance", "office", 0.8), label(3, "appearance", "office", 0.8),
          label(5, "appearance", "kitchen", 0.7)};
}

// The beliefs of a map where place 3 was never a door.
std::vector<double> neverADoor(const DefaultKnowledge& k) {
  std::vector<InstanceUpdate> us = twoRoomsAndADoor();
  us[2] = placeFrom(3, 2, false);
  ConceptualMap m(k);
  m.applyAll(us);
  EXPECT_EQ(m.areas().size(), 1u);
  return m.categoryBelief(m.areas().at(0));
}

void expectOneAreaLike(const ConceptualMap& m, const std::vector<double>& want) {
  ASSERT_EQ(m.areas().size(), 1u);
  EXPECT_TRUE(m.state().segmentation().links().empty());
  const std::vector<double> got = m.categoryBelief(m.areas()[0]);
  for (std::size_t c = 0; c < want.size(); ++c) EXPECT_NEAR(got[c], want[c], 1e-7) << c;
  // The former door place has its own property variables now, with its observation.
  EXPECT_TRUE(m.graph().graph().find("appearance(place3)").has_value());
}

TEST(PlaceProperties, UnmarkingADoorJoinsTheAreas) {
  const KnowledgeBase kb = defaultKb();
  const DefaultKnowledge& k = kb.knowledge();
  const std::vector<double> want = neverADoor(k);
  ConceptualMap m(k);
  m.applyAll(twoRoomsAndADoor());
  ASSERT_EQ(m.areas().size(), 2u);
  EXPECT_FALSE(m.graph().graph().find("appearance(place3)").has_value());
  const UpdateReport r = m.apply(MarkDoor{3, false});
  EXPECT_EQ(r.kind, UpdateReport::Kind::Structural);
  expectOneAreaLike(m, want);
}

TEST(PlaceProperties, UnmarkingADoorFromTheInstanceJson) {
  const KnowledgeBase kb = defaultKb();
  const DefaultKnowledge& k = kb.knowledge();
  const std::vector<double> want = neverADoor(k);
  ConceptualMap m(k);
  m.applyAll(twoRoomsAndADoor());
  const auto us = readInstanceUpdates(nlohmann::json::parse(R"({"doors": [{"place": 3, "door": false}]})"), &k,
                                      &m.state().instance());
  ASSERT_EQ(us.size(), 1u);
  m.applyAll(us);
  expectOneAreaLike(m, want);
  // And back: marking it again splits the area as before.
  m.applyAll(readInstanceUpdates(nlohmann::json::parse(R"({"doors": [{"place": 3, "door": true}]})"), &k,
                                 &m.state().instance()));
  EXPECT_EQ(m.areas().size(), 2u);
  EXPECT_EQ(m.state().segmentation().links().size(), 1u);
}

}  // namespace
}  // namespace loci
