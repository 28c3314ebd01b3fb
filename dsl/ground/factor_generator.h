// The factor part of grounding (internal to the Grounder, dsl/ground/grounder.h): the
// ground tables of cpt, poisson, function, potential, formula and evidence templates,
// each with its provenance.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dsl/ground/bindings.h"
#include "dsl/ground/chain_components.h"
#include "dsl/ground/grounder.h"

namespace loci::dsl {

class FactorGenerator {
 public:
  // Adds factors to g, recording each model factor's structure in `chains`.
  FactorGenerator(const Model& m, const ParameterSet* ps, const GrounderParams& params, const Bindings& bindings,
                  ChainComponents& chains, GroundModel& g)
      : m_(m), ps_(ps), uses_(g.parameters), params_(params), b_(bindings), chains_(chains), g_(g) {}

  // One table per binding of a cpt, poisson, function or potential that satisfies its
  // condition (GroundingError for a variable that does not exist or a bad value).
  void groundFactor(const FactorDecl& f);
  // One table per binding of the formula's leading universal quantifiers, cut by the
  // FormulaCompiler when wide; none where the formula holds whatever the variables.
  void groundFormula(const FormulaDecl& f);
  // The unary [1-p, p] of each observation; likelihoods, so not recorded in `chains`.
  void addEvidence(const std::vector<BoundObservation>& observations);

 private:
  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const;
  // One Declaration per template, shared by the provenance of all its factors.
  std::shared_ptr<const Declaration> declaration(const std::string& name, const SourcePos& pos);
  // The parameter path of v with {x} (the instance bound to x) and {$k} (the state of
  // the k-th table variable, states[k - 1]) filled in.
  std::string interpolate(const Value& v, const Env& env, const std::vector<std::string>* states) const;
  // What value() read: on entry the placeholder for a missing parameter
  // (GrounderParams::placeholderParameters), on return the parameter's value index in
  // GroundModel::parameters (ParamUse::kLiteral for a number).
  struct ParamRead {
    double placeholder = 1.0;
    std::size_t value = ParamUse::kLiteral;
  };
  // A literal, a constant, or a parameter (GroundingError when missing or not finite).
  double value(const Value& v, const Env& env, const std::vector<std::string>* states = nullptr,
               ParamRead* read = nullptr) const;
  // Append a factor and its provenance to the graph, and its structure to `chains`.
  void addFactor(Factor f, Provenance prov, std::vector<VarId> children, std::vector<VarId> parents, bool selfNormalised);
  void addUndirected(Factor f, Provenance prov);
  // The state names of every configuration of `vars`, first variable fastest.
  std::vector<std::vector<std::string>> configurations(const std::vector<VarId>& vars) const;
  // A cpt, poisson or function table: a row over the child's states per configuration
  // of the parents (first fastest), each from the entry keyed by it or the default.
  // `uses` receives the entries read from parameters, in table order (children, then
  // parents, first fastest), mapped to storage order by storeUses.
  std::vector<double> conditionalTable(const FactorDecl& f, const Env& env, VarId child,
                                       const std::vector<VarId>& parents, std::vector<ParamUse>& uses) const;
  // A cpt row holds probabilities summing to 1 (the semantic pass checks the rows it
  // can; values from parameters are known only here).
  void checkCptRow(const Entry& e, const double* row, std::size_t n) const;
  // A potential table over `scope`: unkeyed values in table order, or one per keyed entry.
  std::vector<double> potentialTable(const FactorDecl& f, const Env& env, const std::vector<VarId>& scope,
                                     std::size_t size, std::vector<ParamUse>& uses) const;
  // Records `uses` for the factor about to be added as the graph's next one, built from
  // a table over `scope` in the given order: entries are mapped to the factor's storage
  // order (scope sorted by id).
  void storeUses(std::vector<ParamUse> uses, const std::vector<VarId>& scope, const std::vector<std::size_t>& cards);
  // The ground formula of f under env: relations and instance comparisons fold to
  // constants, atoms that do not exist to false, quantifiers expand over the instances.
  Prop prop(const Formula& f, Env& env) const;

  const Model& m_;
  const ParameterSet* ps_;
  ParameterUses& uses_;  // g_.parameters, filled while values are read
  const GrounderParams& params_;
  const Bindings& b_;
  ChainComponents& chains_;
  GroundModel& g_;
  std::map<std::string, std::shared_ptr<const Declaration>> declarations_;
};

}  // namespace loci::dsl
