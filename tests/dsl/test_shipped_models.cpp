// The shipped conceptual-map models ground against the shipped parameter file, and
// behave as the reference describes (two computers favour a double office over a
// professor's office).
#include <gtest/gtest.h>

#include <cmath>

#include "dsl/grounder.h"
#include "dsl/parse.h"
#include "dsl/semantic.h"
#include "engine/brute_force.h"
#include "engine/evidence.h"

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
  // check works on the model alone; with a parameter file, missing paths are found
  // at grounding with the model line.
  EXPECT_NO_THROW(checkModel(loadModels({kModels + "object_properties.loci"})));
  const ParameterSet empty = ParameterSet::fromText("shape: {}\n");
  const Model model = checkModel(loadModels({kModels + "object_properties.loci"}), &empty);
  Instances in;
  in.addInstance("Area", "a1");
  EXPECT_THROW(Grounder().ground(model, in, &empty), GroundingError);
}

}  // namespace
}  // namespace loci::dsl
