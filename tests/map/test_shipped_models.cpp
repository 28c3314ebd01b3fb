// The shipped conceptual-map models ground with the parameters derived from the shipped
// knowledge, and behave as the reference describes (two computers favour a double
// office over a professor's office).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/exact/brute_force.h"
#include "engine/graph/evidence.h"
#include "map/conceptual_map_grounding.h"
#include "tests/map/map_fixtures.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci::dsl {
namespace {

const std::string kModels = std::string(LOCI_SOURCE_DIR) + "/models/";

TEST(ShippedModels, ObjectPropertiesGroundWithTheKnowledgeParameters) {
  // The shipped knowledge with the site layer, as the conceptual map grounds the models.
  const ParameterSet ps = ConceptualMapGrounding::parameters(maptest::siteKb().knowledge());
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &ps);
  Instances in;
  in.addInstance("Area", "a1");
  in.addInstance("Area", "a2");
  in.addInstance("ObjectClass", "computer");
  in.addRelation("adjacent", {"a1", "a2"});
  for (const char* p : {"p1", "p2", "p3"}) in.addInstance("Place", p);
  in.addRelation("in_area", {"p1", "a1"});
  in.addRelation("in_area", {"p2", "a1"});
  in.addRelation("in_area", {"p3", "a2"});
  GroundModel g = Grounder().ground(model, in, &ps);
  // 2 categories + 3 places x (shape, size, appearance) + 2 counts.
  EXPECT_EQ(g.graph.numVariables(), 13u);
  EXPECT_EQ(g.report.find("shape_given_category")->factors, 3u);
  EXPECT_EQ(g.report.find("connectivity")->factors, 1u);
  EXPECT_EQ(g.report.find("objects")->factors, 2u);
  EXPECT_EQ(g.report.find("(chain normalisers)"), nullptr);  // every cpt child is its own component
}

TEST(ShippedModels, TwoComputersFavourADoubleOffice) {
  const DefaultKnowledge k = maptest::siteKb().knowledge();
  const ParameterSet ps = ConceptualMapGrounding::parameters(k);
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &ps);
  Instances in;
  in.addInstance("Area", "a1");
  in.addInstance("ObjectClass", "computer");
  GroundModel g = Grounder().ground(model, in, &ps);
  // Two computers seen in a1: double office beats professor's office (lambda 2 vs 0.87).
  Evidence e;
  e.clamp(g.graph.id("count(computer,a1)"), 2);
  InferenceResult r = BruteForce().run(condition(g.graph, e));
  const VarId cat = g.graph.id("category(a1)");
  const auto& states = g.graph.variable(cat).states();
  auto p = [&](const std::string& s) {
    return r.marginals[cat][std::find(states.begin(), states.end(), s) - states.begin()];
  };
  EXPECT_GT(p("doubleoffice"), p("professorsoffice"));
  // The ratio is the ratio of the Poisson likelihoods (the priors of both are equal
  // and their shape/size/appearance rows coincide, summed out).
  const double l1 = k.objectClass("computer").lambda(k.categoryIndexOrThrow("doubleoffice"));
  const double l2 = k.objectClass("computer").lambda(k.categoryIndexOrThrow("professorsoffice"));
  EXPECT_NEAR(p("doubleoffice") / p("professorsoffice"),
              (std::exp(-l1) * l1 * l1) / (std::exp(-l2) * l2 * l2), 1e-6);
}

TEST(ShippedModels, CheckWithoutParametersAndAMissingParameterPath) {
  // check works on the model alone; with a parameter file, paths over table states
  // are checked by the semantic pass, paths over instances ({c}) at grounding.
  EXPECT_NO_THROW(checkModel(loadModels({kModels + "object_properties.loci"})));
  const ParameterSet noShape = ParameterSet::fromText("shape: {}\n");
  EXPECT_THROW(checkModel(loadModels({kModels + "object_properties.loci"}), &noShape), SemanticError);
  // The knowledge without object classes: no objects/lambda paths.
  const DefaultKnowledge k = maptest::defaultKb().knowledge();
  std::vector<double> phi;
  for (std::size_t a = 0; a < k.numCategories(); ++a)
    for (std::size_t b = 0; b < k.numCategories(); ++b) phi.push_back(k.connectivity(a, b));
  const DefaultKnowledge noClasses(k.categories(), phi, k.connectivityDefault(), k.properties(), {},
                                   k.defaultDetector(), {});
  const ParameterSet noObjects = ConceptualMapGrounding::parameters(noClasses);
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &noObjects);
  Instances inst;
  inst.addInstance("Area", "a1");
  inst.addInstance("ObjectClass", "computer");
  try {
    Grounder().ground(model, inst, &noObjects);
    FAIL() << "no error";
  } catch (const GroundingError& e) {
    EXPECT_NE(e.message().find("objects/lambda/anteroom/computer"), std::string::npos) << e.what();
  }
}

// P(count(computer,a1)) of the object-properties model grounded with `ps`, exactly.
std::vector<double> countMarginal(const ParameterSet& ps) {
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &ps);
  Instances in;
  in.addInstance("Area", "a1");
  in.addInstance("ObjectClass", "computer");
  const GroundModel g = Grounder().ground(model, in, &ps);
  return BruteForce().run(g.graph).marginals[g.graph.id("count(computer,a1)")];
}

std::vector<double> cliCountMarginal(const std::string& kbArgs, const std::string& instances) {
  const auto r = testing::runCommand(testing::cli() + " query " + kModels + "object_properties.loci" + kbArgs +
                                     " --instances " + instances + " --query 'count(computer,a1)' --json");
  EXPECT_EQ(r.exitCode, 0) << r.err;
  if (r.exitCode != 0) return {};
  return nlohmann::json::parse(r.out)["marginals"]["count(computer,a1)"].get<std::vector<double>>();
}

void expectNear(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << i;
}

// `loci query --kb`: knowledge files give the knowledge base's parameters (layered as
// the map layers them), a plain parameter file after them overrides single values.
TEST(ShippedModels, CliTakesTheParametersOfKnowledgeFiles) {
  const testing::TempDir dir("loci-shipped-models");
  const std::string instances = dir.write("a1.json", R"({"instances": {"Area": ["a1"], "ObjectClass": ["computer"]}})");
  const std::string overrideFile = dir.write("override.yaml", "objects: {lambda: {kitchen: {computer: 4.5}}}\n");
  const std::string files = " --kb " + KnowledgeBase::defaultFile() + " --kb " + maptest::root() +
                            "/examples/map/site-example.yaml";
  ParameterSet ps = ConceptualMapGrounding::parameters(maptest::siteKb().knowledge());
  const std::vector<double> site = countMarginal(ps);
  expectNear(cliCountMarginal(files, instances), site);
  ps.layer(ParameterSet::fromFiles({overrideFile}));
  const std::vector<double> overridden = countMarginal(ps);
  EXPECT_GT(overridden.back(), site.back() + 0.01);  // a kitchen now expects 4.5 computers
  expectNear(cliCountMarginal(files + " --kb " + overrideFile, instances), overridden);
  // The knowledge base stands where its last file stands: an earlier plain file is overridden.
  expectNear(cliCountMarginal(" --kb " + overrideFile + files, instances), site);
}

}  // namespace
}  // namespace loci::dsl
