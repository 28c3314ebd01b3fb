// The semantic checks of a factor template's table (internal to the semantic pass,
// dsl/semantic/semantic.h): its shape and keys, its values, and its parameter paths.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dsl/parser/dsl_limits.h"
#include "dsl/semantic/parameter_set.h"
#include "dsl/semantic/model.h"

namespace loci::dsl {

// The number of a literal or constant value, or, given `params`, of a parameter whose
// path needs no binding; nullopt otherwise (grounding checks it). SemanticError for an
// unknown constant or parameter.
std::optional<double> knownNumber(const Model& m, const ParameterSet* params, const Value& v);

// What is wrong with a cpt row e whose values sum to `sum`; "" when the sum is 1 within
// 1e-6. The grounder applies the same rule to rows whose values come from parameters.
std::string cptRowSumProblem(const Entry& e, double sum);

class TableChecker {
 public:
  TableChecker(const Model& m, const ParameterSet* params, const DslLimits& limits)
      : m_(m), params_(params), limits_(limits) {}

  // The table of f, whose children and parents are the templates given. Throws a
  // SemanticError for a wrong shape, an unknown or missing key, a value out of range,
  // an unnormalised cpt row, (with a ParameterSet) a missing parameter, or a table with
  // more than limits.maxTableEntries entries.
  void check(const FactorDecl& f, const std::vector<const VarDecl*>& children,
             const std::vector<const VarDecl*>& parents) const;

 private:
  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const;
  // The number of configurations of vars (checked against overflow and the limit).
  std::size_t configurations(const FactorDecl& f, const std::vector<const VarDecl*>& vars) const;
  std::size_t card(const VarDecl& v) const { return m_.domains.at(v.domain).states.size(); }
  std::optional<double> number(const Value& v) const { return knownNumber(m_, params_, v); }
  // The tables of each kind: a cpt's rows are distributions over the child, a poisson
  // entry is a rate over a count child 0..N, a function entry a state of the child, a
  // potential's values are finite and >= 0 (unkeyed in table order, or keyed).
  void checkCpt(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                const std::vector<const VarDecl*>& parents) const;
  void checkPoisson(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                    const std::vector<const VarDecl*>& parents) const;
  void checkFunction(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                     const std::vector<const VarDecl*>& parents) const;
  void checkPotential(const FactorDecl& f, const std::vector<const VarDecl*>& children,
                      const std::vector<const VarDecl*>& parents) const;
  // One entry per configuration of `vars` (one state per variable), or a default.
  void checkKeys(const FactorDecl& f, const std::vector<const VarDecl*>& vars, bool allowDefault) const;
  // With a ParameterSet, a path whose only placeholders are table states {$k} is
  // checked for every state of the variables it names ({x} needs instances: grounding).
  void checkStateParameters(const FactorDecl& f, const std::vector<const VarDecl*>& vars) const;
  // The state a function entry names (a whole number names a count state).
  std::string stateName(const Value& v) const;
  // The values of a cpt row known now are probabilities; with `normalised`, they sum to
  // 1 when all are known.
  void checkRow(const Entry& e, bool normalised) const;

  const Model& m_;
  const ParameterSet* params_;
  const DslLimits& limits_;
};

}  // namespace loci::dsl
