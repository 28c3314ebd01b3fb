#include "kb/default/knowledge_base.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "engine/base/error.h"
#include "kb/yaml/knowledge_error.h"

namespace loci {
namespace {

const std::string kDefault = KnowledgeBase::defaultFile();

// A small generic file for layering and validation tests.
const char* kGeneric = R"(schema: loci-knowledge/1
categories: [hallway, office, kitchen]
connectivity:
  default: 0.1
  hallway: {office: 1, kitchen: 0.5}
properties:
  shape:
    values: [elongated, square]
    default: uniform
    given:
      hallway: [0.8, 0.2]
objects:
  default_presence: 0.1
  classes:
    computer:
      given:
        office: 0.6
detectors:
  default: {true_positive: 0.8, true_negative: 0.7}
)";

std::string errorOf(const std::vector<std::pair<std::string, std::string>>& texts) {
  try {
    KnowledgeBase::fromTexts(texts);
  } catch (const KnowledgeError& e) {
    return e.what();
  } catch (const FormatError& e) {
    return std::string("FormatError:") + e.what();
  }
  return "(no error)";
}

// Replaces the first occurrence of `from` in the generic text.
std::string genericWith(const std::string& from, const std::string& to) {
  std::string s = kGeneric;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(KnowledgeBase, ShippedDefaultHasTheOriginalSizes) {
  const KnowledgeBase kb = KnowledgeBase::load({kDefault});
  const DefaultKnowledge& k = kb.knowledge();
  EXPECT_EQ(k.numCategories(), 11u);
  ASSERT_EQ(k.properties().size(), 3u);
  EXPECT_EQ(k.property("shape").numValues(), 3u);
  EXPECT_EQ(k.property("size").numValues(), 3u);
  EXPECT_EQ(k.property("appearance").numValues(), 7u);
  EXPECT_EQ(k.objectClasses().size(), 6u);
}

// The shipped file, read by loci, against the original transcription read directly.
TEST(KnowledgeBase, ShippedDefaultMatchesTheOriginal) {
  const std::string orig = std::string(LOCI_SHARED_DIR) + "/reference/original-default-knowledge/conceptual-map.yaml";
  if (!std::filesystem::exists(orig)) GTEST_SKIP() << "no " << orig;
  const YAML::Node o = YAML::LoadFile(orig);
  const DefaultKnowledge k = KnowledgeBase::load({kDefault}).knowledge();
  std::vector<std::string> cats;
  for (const auto& c : o["room_categories"]) cats.push_back(c.as<std::string>());
  ASSERT_EQ(k.categories(), cats);
  const double dflt = o["connectivity"]["default"].as<double>();
  for (std::size_t a = 0; a < cats.size(); ++a)
    for (std::size_t b = 0; b < cats.size(); ++b) {
      double want = dflt;
      for (const auto& p : o["connectivity"]["pairs"])
        if ((p[0].as<std::string>() == cats[a] && p[1].as<std::string>() == cats[b]) ||
            (p[1].as<std::string>() == cats[a] && p[0].as<std::string>() == cats[b]))
          want = p[2].as<double>();
      EXPECT_DOUBLE_EQ(k.connectivity(a, b), want) << cats[a] << " " << cats[b];
    }
  for (const std::string prop : {"shape", "size", "appearance"}) {
    const PropertyModel& pm = k.property(prop);
    std::vector<std::string> values;
    for (const auto& v : o[prop]["values"]) values.push_back(v.as<std::string>());
    ASSERT_EQ(pm.values(), values);
    for (std::size_t c = 0; c < cats.size(); ++c) {
      const YAML::Node r = o[prop]["given_category"][cats[c]];
      for (std::size_t v = 0; v < values.size(); ++v) {
        const double want = r.IsScalar() && !r.IsSequence()
                                ? (r.as<std::string>() == values[v] ? 0.88 : 0.02)
                                : r[v].as<double>();
        EXPECT_NEAR(pm.p(v, c), want, 1e-9) << prop << " " << cats[c] << " " << values[v];
      }
    }
  }
  std::vector<std::string> classes;
  for (const auto& c : o["objects"]["classes"]) classes.push_back(c.as<std::string>());
  ASSERT_EQ(k.objectClasses().size(), classes.size());
  for (const auto& cls : classes) {
    const ObjectClassModel& m = k.objectClass(cls);
    EXPECT_DOUBLE_EQ(*m.searchCost(), o["objects"]["search_cost_inroom"][cls].as<double>());
    for (std::size_t c = 0; c < cats.size(); ++c) {
      const double p = o["objects"]["existence_given_category"][cats[c]][cls].as<double>();
      EXPECT_NEAR(m.lambda(c), -std::log(1 - p), 1e-12);
      EXPECT_NEAR(m.presence(c), p, 1e-12);
    }
  }
  const auto& oom = o["object_observation_models"];
  EXPECT_DOUBLE_EQ(k.defaultDetector().truePositive, oom["default"]["true_positive"].as<double>());
  EXPECT_DOUBLE_EQ(k.defaultDetector().trueNegative, oom["default"]["true_negative"].as<double>());
  EXPECT_DOUBLE_EQ(k.detector("book").truePositive, oom["book_in_room"]["true_positive"].as<double>());
  EXPECT_DOUBLE_EQ(k.detector("book").trueNegative, oom["book_in_room"]["true_negative"].as<double>());
  EXPECT_DOUBLE_EQ(k.detector("book", "on_table").truePositive, oom["book_on_table"]["true_positive"].as<double>());
  EXPECT_DOUBLE_EQ(k.detector("computer").truePositive, oom["default"]["true_positive"].as<double>());
}

TEST(KnowledgeBase, ShippedSiteExampleLayersOverTheDefault) {
  const std::string site = std::string(LOCI_SOURCE_DIR) + "/examples/map/site-example.yaml";
  const KnowledgeBase generic = KnowledgeBase::load({kDefault});
  const KnowledgeBase kb = KnowledgeBase::load({kDefault, site});
  const DefaultKnowledge& k = kb.knowledge();
  const std::size_t dbl = k.categoryIndexOrThrow("doubleoffice"), kit = k.categoryIndexOrThrow("kitchen"),
                    meet = k.categoryIndexOrThrow("meetingroom"), prof = k.categoryIndexOrThrow("professorsoffice");
  EXPECT_DOUBLE_EQ(k.objectClass("computer").lambda(dbl), 2.0);
  EXPECT_EQ(kb.provenance("objects/classes/computer/given/doubleoffice").file, site);
  EXPECT_EQ(kb.provenance("objects/classes/computer/given/professorsoffice").file, kDefault);
  EXPECT_DOUBLE_EQ(k.objectClass("computer").lambda(prof), generic.knowledge().objectClass("computer").lambda(prof));
  EXPECT_DOUBLE_EQ(k.connectivity(meet, kit), 0.4);
  EXPECT_EQ(kb.provenance("connectivity/meetingroom/kitchen").file, site);
  EXPECT_DOUBLE_EQ(k.detector("computer").truePositive, 0.9);
  EXPECT_DOUBLE_EQ(k.detector("computer").trueNegative, 0.8);
  // Everything the site does not mention is the generic knowledge.
  for (std::size_t a = 0; a < k.numCategories(); ++a)
    for (std::size_t b = 0; b < k.numCategories(); ++b)
      if (!((a == meet && b == kit) || (a == kit && b == meet))) {
        EXPECT_DOUBLE_EQ(k.connectivity(a, b), generic.knowledge().connectivity(a, b));
      }
  for (std::size_t i = 0; i < k.properties().size(); ++i)
    EXPECT_TRUE(k.properties()[i].equals(generic.knowledge().properties()[i]));
}

TEST(KnowledgeBase, LambdaFromPresenceAndExplicitCount) {
  const KnowledgeBase kb = KnowledgeBase::fromTexts(
      {{"generic.yaml", kGeneric},
       {"site.yaml", "objects:\n  classes:\n    computer:\n      given:\n        hallway: {expected_count: 2}\n"}});
  const DefaultKnowledge& k = kb.knowledge();
  const ObjectClassModel& comp = k.objectClass("computer");
  const std::size_t office = k.categoryIndexOrThrow("office"), hall = k.categoryIndexOrThrow("hallway"),
                    kitchen = k.categoryIndexOrThrow("kitchen");
  EXPECT_NEAR(comp.lambda(office), -std::log(1 - 0.6), 1e-12);
  EXPECT_NEAR(comp.pmf(0, office), 0.4, 1e-12);  // p(n = 0) = 1 - P(at least one)
  EXPECT_EQ(comp.expected(office).source, ExpectedCount::Source::PresenceProbability);
  EXPECT_DOUBLE_EQ(comp.lambda(hall), 2.0);
  EXPECT_EQ(comp.expected(hall).source, ExpectedCount::Source::ExplicitCount);
  EXPECT_NEAR(comp.pmf(2, hall), 2.0 * std::exp(-2.0), 1e-12);  // 2^2 e^-2 / 2!
  EXPECT_NEAR(comp.lambda(kitchen), -std::log(0.9), 1e-12);    // default_presence
  // The truncated distribution carries all the mass and its mean approaches lambda.
  const auto d = comp.countDistribution(hall, 30);
  double total = 0, mean = 0;
  for (std::size_t n = 0; n < d.size(); ++n) total += d[n], mean += static_cast<double>(n) * d[n];
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_NEAR(mean, 2.0, 1e-9);
  EXPECT_EQ(kb.provenance("objects/classes/computer/given/hallway").file, "site.yaml");
  EXPECT_EQ(kb.provenance("objects/classes/computer/given/office").file, "generic.yaml");
  const ValueOrigin viaDefault = kb.provenance("objects/classes/computer/given/kitchen");
  EXPECT_TRUE(viaDefault.viaDefault);
  EXPECT_EQ(viaDefault.yamlPath, "objects/default_presence");
}

TEST(KnowledgeBase, SiteOverridesValueByValueWithProvenance) {
  const std::string site =
      "# site knowledge\n"
      "connectivity:\n"
      "  kitchen: {hallway: 0.9}\n"  // line 3, the pair written the other way round
      "properties:\n"
      "  shape:\n"
      "    given:\n"
      "      office: {mode: square, p: 0.7}\n"  // line 7
      "detectors:\n"
      "  in_room:\n"
      "    computer: {true_positive: 0.95}\n";  // line 10
  const KnowledgeBase kb = KnowledgeBase::fromTexts({{"generic.yaml", kGeneric}, {"site.yaml", site}});
  const DefaultKnowledge& k = kb.knowledge();
  const std::size_t h = k.categoryIndexOrThrow("hallway"), o = k.categoryIndexOrThrow("office"),
                    ki = k.categoryIndexOrThrow("kitchen");
  EXPECT_DOUBLE_EQ(k.connectivity(h, ki), 0.9);
  EXPECT_DOUBLE_EQ(k.connectivity(ki, h), 0.9);
  EXPECT_DOUBLE_EQ(k.connectivity(h, o), 1.0);   // untouched generic value
  EXPECT_DOUBLE_EQ(k.connectivity(o, ki), 0.1);  // default
  const ValueOrigin p1 = kb.provenance("connectivity/hallway/kitchen");
  EXPECT_EQ(p1.file, "site.yaml");
  EXPECT_EQ(p1.layer, 1u);
  EXPECT_EQ(p1.yamlPath, "connectivity/kitchen/hallway");
  EXPECT_EQ(p1.line, 3u);
  EXPECT_FALSE(p1.viaDefault);
  const ValueOrigin p2 = kb.provenance("connectivity/office/hallway");
  EXPECT_EQ(p2.file, "generic.yaml");
  EXPECT_EQ(p2.yamlPath, "connectivity/hallway/office");
  EXPECT_EQ(p2.line, 5u);
  const ValueOrigin p3 = kb.provenance("connectivity/office/kitchen");
  EXPECT_TRUE(p3.viaDefault);
  EXPECT_EQ(p3.yamlPath, "connectivity/default");
  EXPECT_EQ(p3.file, "generic.yaml");
  // Property rows: the site row replaces the office row whole; hallway keeps the generic row.
  const PropertyModel& shape = k.property("shape");
  EXPECT_DOUBLE_EQ(shape.p(shape.valueIndexOrThrow("square"), o), 0.7);
  EXPECT_DOUBLE_EQ(shape.p(shape.valueIndexOrThrow("elongated"), o), 0.3);
  EXPECT_DOUBLE_EQ(shape.p(shape.valueIndexOrThrow("elongated"), h), 0.8);
  EXPECT_EQ(kb.provenance("properties/shape/given/office").line, 7u);
  EXPECT_EQ(kb.provenance("properties/shape/given/office").file, "site.yaml");
  EXPECT_EQ(kb.provenance("properties/shape/given/hallway").file, "generic.yaml");
  EXPECT_TRUE(kb.provenance("properties/shape/given/kitchen").viaDefault);
  // Detector: tp from the site, tn inherited from the default.
  EXPECT_DOUBLE_EQ(k.detector("computer").truePositive, 0.95);
  EXPECT_DOUBLE_EQ(k.detector("computer").trueNegative, 0.7);
  EXPECT_EQ(kb.provenance("detectors/in_room/computer/true_positive").line, 10u);
  EXPECT_TRUE(kb.provenance("detectors/in_room/computer/true_negative").viaDefault);
  EXPECT_THROW(kb.provenance("connectivity/hallway/garage"), InvalidArgument);
  EXPECT_THROW(kb.provenance("nothing/here"), InvalidArgument);
}

TEST(KnowledgeBase, SiteAddsCategoriesAndTheyTakeDefaults) {
  const KnowledgeBase kb = KnowledgeBase::fromTexts(
      {{"generic.yaml", kGeneric}, {"site.yaml", "categories: [office, lounge]\nconnectivity:\n  lounge: {hallway: 0.7}\n"}});
  const DefaultKnowledge& k = kb.knowledge();
  ASSERT_EQ(k.numCategories(), 4u);
  EXPECT_EQ(k.categories().back(), "lounge");
  const std::size_t l = k.categoryIndexOrThrow("lounge");
  EXPECT_DOUBLE_EQ(k.connectivity(l, k.categoryIndexOrThrow("hallway")), 0.7);
  EXPECT_DOUBLE_EQ(k.property("shape").p(0, l), 0.5);
  EXPECT_NEAR(k.objectClass("computer").presence(l), 0.1, 1e-12);
  EXPECT_EQ(kb.provenance("categories/3").file, "site.yaml");
  EXPECT_EQ(kb.provenance("categories/0").file, "generic.yaml");
}

TEST(KnowledgeBase, ValidationErrorsNameFileAndPath) {
  const auto has = [](const std::string& msg, const std::string& what) {
    return msg.find(what) != std::string::npos;
  };
  std::string e = errorOf({{"g.yaml", genericWith("[0.8, 0.2]", "[0.8, 0.3]")}});
  EXPECT_TRUE(has(e, "g.yaml:11: properties/shape/given/hallway: row sums to")) << e;
  e = errorOf({{"g.yaml", genericWith("[0.8, 0.2]", "[0.8, 0.1, 0.1]")}});
  EXPECT_TRUE(has(e, "properties/shape/given/hallway: row has 3 entries")) << e;
  e = errorOf({{"g.yaml", genericWith("kitchen: 0.5", "garage: 0.5")}});
  EXPECT_TRUE(has(e, "g.yaml:5: connectivity/hallway/garage: unknown room category 'garage'")) << e;
  e = errorOf({{"g.yaml", genericWith("office: 0.6", "office: 1")}});
  EXPECT_TRUE(has(e, "objects/classes/computer/given/office: probability 1.000000 is outside [0, 1)")) << e;
  e = errorOf({{"g.yaml", genericWith("office: 0.6", "office: {expected_count: -2}")}});
  EXPECT_TRUE(has(e, "objects/classes/computer/given/office/expected_count: negative count")) << e;
  e = errorOf({{"g.yaml", genericWith("true_negative: 0.7", "true_negative: 1.5")}});
  EXPECT_TRUE(has(e, "detectors/default/true_negative: probability")) << e;
  e = errorOf({{"g.yaml", genericWith("office: 1,", "office: -1,")}});
  EXPECT_TRUE(has(e, "connectivity/hallway/office: potential must be >= 0")) << e;
  e = errorOf({{"g.yaml", genericWith("schema:", "colour: red\nschema:")}});
  EXPECT_TRUE(has(e, "g.yaml:1: colour: unknown key 'colour'")) << e;
  e = errorOf({{"g.yaml", genericWith("hallway: [0.8, 0.2]", "hallway: {mode: round, p: 0.8}")}});
  EXPECT_TRUE(has(e, "properties/shape/given/hallway/mode: unknown value 'round'")) << e;
  e = errorOf({{"g.yaml", genericWith("hallway: [0.8, 0.2]", "hallway: [0.8, x]")}});
  EXPECT_TRUE(has(e, "properties/shape/given/hallway/1: expected a number")) << e;
  e = errorOf({{"g.yaml", genericWith("    default: uniform\n", "")}});
  EXPECT_TRUE(has(e, "properties/shape/given: no row for category 'office' and no default")) << e;
  e = errorOf({{"g.yaml", genericWith("categories: [hallway, office, kitchen]", "categories: [hallway, office, kitchen, office]")}});
  EXPECT_TRUE(has(e, "categories/3: 'office' is listed twice")) << e;
  e = errorOf({{"g.yaml", genericWith("hallway: {office: 1", "hallway: {office: 1, office: 2")}});
  EXPECT_TRUE(has(e, "g.yaml:5: connectivity/hallway/office: key 'office' is given twice")) << e;
  // Errors in a later layer name that file.
  e = errorOf({{"g.yaml", kGeneric}, {"site.yaml", "\nconnectivity:\n  office: {kitchen: 0.3, attic: 1}\n"}});
  EXPECT_TRUE(has(e, "site.yaml:3: connectivity/office/attic: unknown room category 'attic'")) << e;
  e = errorOf({{"g.yaml", kGeneric}, {"site.yaml", "connectivity:\n  office: {kitchen: 0.3}\n  kitchen: {office: 0.4}\n"}});
  EXPECT_TRUE(has(e, "site.yaml:3: connectivity/kitchen/office: pair listed twice")) << e;
  e = errorOf({{"g.yaml", "- a\n- b\n"}});
  EXPECT_TRUE(has(e, "g.yaml:1: (top): the top level must be a mapping")) << e;
  e = errorOf({{"g.yaml", "? [a, b]\n: 1\n"}});
  EXPECT_TRUE(has(e, "g.yaml:1: (top): top-level keys must be names")) << e;
  e = errorOf({{"g.yaml", "categories: [a, b\n"}});
  EXPECT_TRUE(has(e, "FormatError:g.yaml:")) << e;
  EXPECT_THROW(KnowledgeBase::load({"/nonexistent/k.yaml"}), FormatError);
  EXPECT_THROW(KnowledgeBase::load({}), InvalidArgument);
}

}  // namespace
}  // namespace loci
