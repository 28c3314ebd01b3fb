// The result of grounding: a factor graph plus, for every factor, where it came from
// (template, bindings, source line), which variables are auxiliary, the chain
// components, which entries read which param("...") values, and a report counting
// variables and factors per template.
#pragma once

#include <iosfwd>
#include <memory>
#include <optional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "dsl/ground/parameter_uses.h"
#include "dsl/parser/source_pos.h"
#include "engine/graph/factor_graph.h"

namespace loci::dsl {

enum class FactorRole {
  Model,       // a cpt, poisson, function, potential or formula table
  Auxiliary,   // the hard equivalence defining an auxiliary variable
  Normaliser,  // 1 / Z(x_pa(tau)) of a chain component
  Evidence,    // a soft-evidence unary [1-p, p]
};
std::string toString(FactorRole r);

// The declaration a factor comes from, shared by all its ground factors.
struct Declaration {
  std::string name;
  SourcePos pos;
};

struct Provenance {
  std::shared_ptr<const Declaration> declaration;
  std::string bindings;  // "x=A, y=B"
  FactorRole role = FactorRole::Model;

  const std::string& templateName() const { return declaration->name; }
  const SourcePos& pos() const { return declaration->pos; }
};

struct GroundingReport {
  struct Row {
    std::string templateName;
    std::string kind;  // var, cpt, poisson, function, potential, formula, evidence, chain
    std::size_t variables = 0;
    std::size_t factors = 0;
    std::size_t auxVariables = 0;
    std::size_t auxFactors = 0;
  };
  std::vector<Row> rows;  // in declaration order
  std::size_t totalVariables = 0;
  std::size_t totalFactors = 0;

  const Row* find(const std::string& templateName) const;
  // The row of a template, appended on first use (so rows keep declaration order).
  Row& row(const std::string& templateName, const std::string& kind);
  void print(std::ostream& os) const;
  nlohmann::ordered_json toJson() const;
};

// A chain component tau of the LWF chain graph (docs/model-language.md): its
// variables, the model and auxiliary factors over them A(tau), its parents pa(tau),
// and the factor 1/Z(x_pa) the grounder added for it, if any. A component holding a
// single cpt, poisson or function is normalised already (selfNormalised); one without
// factors is a variable no table mentions (uniform).
struct ChainComponent {
  std::vector<VarId> variables;
  std::vector<std::size_t> factors;
  std::vector<VarId> parents;
  std::optional<std::size_t> normaliser;
  bool selfNormalised = false;
};

struct GroundModel {
  FactorGraph graph;
  std::vector<Provenance> provenance;  // per factor
  std::vector<bool> auxiliary;         // per variable
  std::vector<std::string> variableTemplate;  // per variable: template (or formula, for aux)
  // Every variable in one component; parents' components before their children's.
  // Evidence factors belong to none (they are likelihoods, not part of the model).
  std::vector<ChainComponent> components;
  ParameterUses parameters;  // the param("...") values the model factors read
  GroundingReport report;

  // Ids of the non-auxiliary variables.
  std::vector<VarId> modelVariables() const;
};

}  // namespace loci::dsl
