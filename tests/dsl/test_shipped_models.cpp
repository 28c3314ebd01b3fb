// The shipped conceptual-map models ground against the shipped parameter file, and
// behave as the reference describes (two computers favour a double office over a
// professor's office).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/exact/brute_force.h"
#include "engine/graph/evidence.h"

namespace loci::dsl {
namespace {

const std::string kModels = std::string(LOCI_SOURCE_DIR) + "/models/";

TEST(ShippedModels, ObjectPropertiesGroundWithTheParameterFile) {
  const ParameterSet ps = ParameterSet::fromFiles({kModels + "params/default.yaml"});
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &ps);
  Instances in;
  in.addInstance("Area", "a1");
  in.addInstance("Area", "a2");
  in.addInstance("ObjectClass", "computer");
  in.addRelation("adjacent", {"a1", "a2"});
  GroundModel g = Grounder().ground(model, in, &ps);
  // 2 areas x (category, shape, size, appearance) + 2 counts.
  EXPECT_EQ(g.graph.numVariables(), 10u);
  EXPECT_EQ(g.report.find("connectivity")->factors, 1u);
  EXPECT_EQ(g.report.find("objects")->factors, 2u);
  EXPECT_EQ(g.report.find("(chain normalisers)"), nullptr);  // every cpt child is its own component
}

TEST(ShippedModels, TwoComputersFavourADoubleOffice) {
  const ParameterSet ps = ParameterSet::fromFiles({kModels + "params/default.yaml"});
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
  const double l1 = 2.0, l2 = 0.865224;
  EXPECT_NEAR(p("doubleoffice") / p("professorsoffice"),
              (std::exp(-l1) * l1 * l1) / (std::exp(-l2) * l2 * l2), 1e-6);
}

TEST(ShippedModels, CheckWithoutParametersAndAMissingParameterPath) {
  // check works on the model alone; with a parameter file, paths over table states
  // are checked by the semantic pass, paths over instances ({c}) at grounding.
  EXPECT_NO_THROW(checkModel(loadModels({kModels + "object_properties.loci"})));
  const ParameterSet noShape = ParameterSet::fromText("shape: {}\n");
  EXPECT_THROW(checkModel(loadModels({kModels + "object_properties.loci"}), &noShape), SemanticError);
  std::ifstream in(kModels + "params/default.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  const ParameterSet noObjects = ParameterSet::fromText(text.substr(0, text.find("\nobjects:")));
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

TEST(ShippedModels, KbCheckTriesEveryStateOfATableParameterPath) {
  const std::string text =
      "domain Category = {office, kitchen};\ndomain Shape = {square, round};\ntype Area;\n"
      "var category(a: Area): Category;\nvar shape(a: Area): Shape;\n"
      "cpt shape_given_category: shape(a) | category(a) for a: Area {\n"
      "  default: [param(\"shape/{$2}/square\"), param(\"shape/{$2}/round\")]\n}\n";
  const ParameterSet partial = ParameterSet::fromText("shape:\n  office: {square: 0.5, round: 0.5}\n");
  try {
    checkModel(parseModel(text, "kb.loci"), &partial);
    FAIL() << "no error";
  } catch (const SemanticError& e) {
    EXPECT_EQ(e.message(), "unknown parameter 'shape/kitchen/square': no key 'kitchen' under 'shape'");
    EXPECT_EQ(e.line(), 7u);
  }
  const ParameterSet full =
      ParameterSet::fromText("shape:\n  office: {square: 0.5, round: 0.5}\n  kitchen: {square: 0.2, round: 0.8}\n");
  EXPECT_NO_THROW(checkModel(parseModel(text, "kb.loci"), &full));
}

}  // namespace
}  // namespace loci::dsl
