// A factor graph: variables, factors over them, and the variable-factor adjacency.
// The joint it defines is p(x) = (1/Z) * prod_a f_a(x_a).
#pragma once

#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/graph/factor.h"
#include "engine/graph/variable.h"

namespace loci {

class FactorGraph {
 public:
  FactorGraph() = default;
  // The graph of these variables (ids 0, 1, ... in order) and factors, checked as
  // addVariable and addFactor check them; built with one allocation per adjacency
  // list, for readers that have the whole model at hand.
  FactorGraph(std::vector<Variable> vars, std::vector<Factor> factors);

  // Adds a variable; its name must be new. Returns its id (ids are 0, 1, 2, ...).
  VarId addVariable(Variable v);
  // Adds a factor over existing variables, with matching cardinalities. Log-space
  // factors are accepted and stored as they are. Returns the factor's index.
  std::size_t addFactor(Factor f);
  // Replaces factor i (same scope required), for incremental updates.
  void setFactor(std::size_t i, Factor f);

  std::size_t numVariables() const { return vars_.size(); }
  std::size_t numFactors() const { return factors_.size(); }
  const Variable& variable(VarId v) const;
  const std::vector<Variable>& variables() const { return vars_; }
  const Factor& factor(std::size_t i) const;
  const std::vector<Factor>& factors() const { return factors_; }
  // Indices of the factors whose scope holds v.
  const std::vector<std::size_t>& factorsOf(VarId v) const;
  std::optional<VarId> find(const std::string& name) const;
  // Like find, but throws InvalidArgument naming the variable.
  VarId id(const std::string& name) const;
  std::vector<std::size_t> cards() const;

  // sum_a log f_a(x_a): -inf for an impossible assignment (indexed by VarId).
  double logScore(std::span<const std::size_t> assignment) const;

  void print(std::ostream& os) const;
  bool equals(const FactorGraph& other, double tol = 1e-9) const;

 private:
  std::vector<Variable> vars_;
  std::vector<Factor> factors_;
  std::vector<std::vector<std::size_t>> adjacency_;
  std::unordered_map<std::string, VarId> byName_;
};

std::ostream& operator<<(std::ostream& os, const FactorGraph& g);

}  // namespace loci
