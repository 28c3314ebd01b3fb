// The front of grounding: reads the instances, grounds the variable templates, then
// the factor templates and formulas, normalises the chain components, and adds the
// evidence last (likelihoods take no part in the normalisation).
#include "dsl/ground/grounder.h"

#include "dsl/ground/bindings.h"
#include "dsl/ground/chain_components.h"
#include "dsl/ground/factor_generator.h"

namespace loci::dsl {

GroundModel Grounder::ground(const Model& model, const Instances& instances, const ParameterSet* parameters) const {
  GroundModel g;
  Bindings bindings(model, instances);
  for (const auto& s : model.program.statements) {
    if (const auto* v = std::get_if<VarDecl>(&s)) {
      auto& row = g.report.row(v->name, "var");
      row.variables += bindings.addVariables(model.variables.at(v->name), g);
    }
  }
  const auto observations = bindings.observations(instances);
  ChainComponents chains(model);
  FactorGenerator factors(model, parameters, params_, bindings, chains, g);
  for (const auto& f : model.factors) factors.groundFactor(f);
  for (const auto& f : model.formulas) factors.groundFormula(f);
  if (const std::size_t normalisers = chains.normalise(g, params_.maxComponentStates))
    g.report.row("(chain normalisers)", "chain").factors += normalisers;
  factors.addEvidence(observations);
  g.report.totalVariables = g.graph.numVariables();
  g.report.totalFactors = g.graph.numFactors();
  return g;
}

}  // namespace loci::dsl
