// A learned parameter layer (loci learn --out) stacks in the knowledge base like a site
// file: its values land where the knowledge keeps them, with the learned file as their
// origin; a path the knowledge has no place for, or a row with a gap, is refused.
#include <gtest/gtest.h>

#include "kb/default/knowledge_base.h"
#include "kb/default/learned_layer.h"
#include "kb/yaml/knowledge_error.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

const char* kLearned = R"(connectivity:
  hallway:
    kitchen: 0.75
  kitchen:
    hallway: 0.75
shape:
  given_category:
    kitchen:
      0: 0.2
      1: 0.5
      2: 0.3
objects:
  lambda:
    kitchen:
      book: 1.5
provenance:
  source: learned
  data: plans.json
  values:
    connectivity/hallway/kitchen: {status: learned, standard_error: 0.05, tied: 2}
)";

class LearnedLayerTest : public ::testing::Test {
 protected:
  KnowledgeBase load(const std::string& text) {
    return KnowledgeBase::load({KnowledgeBase::defaultFile(), dir_.write("learned.yaml", text)});
  }
  testing::TempDir dir_{"loci-learned-layer"};
};

TEST_F(LearnedLayerTest, ValuesLandWhereTheKnowledgeKeepsThem) {
  const KnowledgeBase kb = load(kLearned);
  const DefaultKnowledge& k = kb.knowledge();
  const std::size_t hallway = k.categoryIndexOrThrow("hallway"), kitchen = k.categoryIndexOrThrow("kitchen");
  EXPECT_DOUBLE_EQ(k.connectivity(hallway, kitchen), 0.75);
  EXPECT_DOUBLE_EQ(k.connectivity(kitchen, hallway), 0.75);
  const std::vector<double>& row = k.findProperty("shape")->given(kitchen);
  ASSERT_EQ(row.size(), 3u);
  EXPECT_NEAR(row[0], 0.2, 1e-12);
  EXPECT_NEAR(row[1], 0.5, 1e-12);
  EXPECT_NEAR(row[2], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(k.findObjectClass("book")->expected(kitchen).lambda, 1.5);
  // The untouched values are the generic file's.
  const KnowledgeBase generic = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  const std::size_t office = k.categoryIndexOrThrow("singleoffice");
  EXPECT_DOUBLE_EQ(k.connectivity(hallway, office), generic.knowledge().connectivity(hallway, office));
  // Origins name the learned file, at the value's line where the node is the learned one.
  const ValueOrigin o = kb.provenance("connectivity/hallway/kitchen");
  EXPECT_NE(o.file.find("learned.yaml"), std::string::npos);
  EXPECT_EQ(o.line, 3u);
  EXPECT_EQ(o.layer, 1u);
  EXPECT_NE(kb.provenance("properties/shape/given/kitchen").file.find("learned.yaml"), std::string::npos);
}

TEST_F(LearnedLayerTest, OnlyLearnedLayersAreTranslated) {
  EXPECT_TRUE(LearnedLayer::isLearned(YAML::Load(kLearned)));
  const YAML::Node site = YAML::Load("connectivity: {hallway: {kitchen: 0.5}}\nprovenance: {source: hand}\n");
  EXPECT_FALSE(LearnedLayer::isLearned(site));
  EXPECT_TRUE(LearnedLayer::asKnowledge(site, "site.yaml")["provenance"]);  // left as it is
}

TEST_F(LearnedLayerTest, PathsWithoutAPlaceAndGappedRowsAreRefused) {
  try {
    load("weights: {w1: 0.5}\nprovenance: {source: learned}\n");
    ADD_FAILURE() << "no error";
  } catch (const KnowledgeError& e) {
    EXPECT_EQ(e.yamlPath(), "weights");
    EXPECT_NE(std::string(e.what()).find("learned.yaml:1"), std::string::npos) << e.what();
  }
  try {
    load("shape:\n  given_category:\n    kitchen: {0: 0.5, 2: 0.5}\nprovenance: {source: learned}\n");
    ADD_FAILURE() << "no error";
  } catch (const KnowledgeError& e) {
    EXPECT_EQ(e.yamlPath(), "shape/given_category/kitchen");
    EXPECT_NE(std::string(e.what()).find("lacks entry 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace loci
