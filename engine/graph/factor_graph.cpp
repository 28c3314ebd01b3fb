#include "engine/graph/factor_graph.h"

#include <cmath>
#include <limits>
#include <ostream>
#include <utility>

#include "engine/base/error.h"

namespace loci {

FactorGraph::FactorGraph(std::vector<Variable> vars, std::vector<Factor> factors) {
  vars_.reserve(vars.size());
  adjacency_.reserve(vars.size());
  byName_.reserve(vars.size());
  for (Variable& v : vars) addVariable(std::move(v));
  std::vector<std::size_t> degree(vars_.size(), 0);
  for (const Factor& f : factors)
    for (VarId v : f.vars())
      if (v < degree.size()) ++degree[v];  // an unknown id is addFactor's error
  for (VarId v = 0; v < vars_.size(); ++v) adjacency_[v].reserve(degree[v]);
  factors_.reserve(factors.size());
  for (Factor& f : factors) addFactor(std::move(f));
}

VarId FactorGraph::addVariable(Variable v) {
  LOCI_REQUIRE(!byName_.count(v.name()), "factor graph: variable '" + v.name() + "' already exists");
  LOCI_REQUIRE(vars_.size() < std::numeric_limits<VarId>::max(), "factor graph: too many variables");
  const auto id = static_cast<VarId>(vars_.size());
  byName_.emplace(v.name(), id);
  vars_.push_back(std::move(v));
  adjacency_.emplace_back();
  return id;
}

std::size_t FactorGraph::addFactor(Factor f) {
  for (std::size_t i = 0; i < f.arity(); ++i) {
    const VarId v = f.vars()[i];
    LOCI_REQUIRE(v < vars_.size(), "factor graph: factor uses unknown variable id " + std::to_string(v));
    LOCI_REQUIRE(f.cards()[i] == vars_[v].card(),
                 "factor graph: factor gives variable '" + vars_[v].name() + "' " + std::to_string(f.cards()[i]) +
                     " states, the variable has " + std::to_string(vars_[v].card()));
  }
  const std::size_t idx = factors_.size();
  for (VarId v : f.vars()) adjacency_[v].push_back(idx);
  factors_.push_back(std::move(f));
  return idx;
}

void FactorGraph::setFactor(std::size_t i, Factor f) {
  LOCI_REQUIRE(i < factors_.size(), "factor graph: no factor " + std::to_string(i));
  LOCI_REQUIRE(f.vars() == factors_[i].vars() && f.cards() == factors_[i].cards(),
               "factor graph: setFactor must keep the scope of factor " + std::to_string(i));
  factors_[i] = std::move(f);
}

const Variable& FactorGraph::variable(VarId v) const {
  LOCI_REQUIRE(v < vars_.size(), "factor graph: no variable " + std::to_string(v));
  return vars_[v];
}

const Factor& FactorGraph::factor(std::size_t i) const {
  LOCI_REQUIRE(i < factors_.size(), "factor graph: no factor " + std::to_string(i));
  return factors_[i];
}

const std::vector<std::size_t>& FactorGraph::factorsOf(VarId v) const {
  LOCI_REQUIRE(v < vars_.size(), "factor graph: no variable " + std::to_string(v));
  return adjacency_[v];
}

std::optional<VarId> FactorGraph::find(const std::string& name) const {
  auto it = byName_.find(name);
  if (it == byName_.end()) return std::nullopt;
  return it->second;
}

VarId FactorGraph::id(const std::string& name) const {
  auto v = find(name);
  if (!v) throw InvalidArgument("factor graph: no variable named '" + name + "'");
  return *v;
}

std::vector<std::size_t> FactorGraph::cards() const {
  std::vector<std::size_t> c(vars_.size());
  for (std::size_t i = 0; i < vars_.size(); ++i) c[i] = vars_[i].card();
  return c;
}

double FactorGraph::logScore(std::span<const std::size_t> assignment) const {
  LOCI_REQUIRE(assignment.size() == vars_.size(), "factor graph: assignment has the wrong size");
  double s = 0.0;
  for (const Factor& f : factors_) {
    const double v = f.valueAt(assignment);
    s += f.space() == Space::Log ? v : (v > 0.0 ? std::log(v) : -std::numeric_limits<double>::infinity());
  }
  return s;
}

void FactorGraph::print(std::ostream& os) const {
  os << "FactorGraph: " << vars_.size() << " variables, " << factors_.size() << " factors\n";
  for (std::size_t i = 0; i < vars_.size(); ++i) os << "  x" << i << " " << vars_[i] << "\n";
  for (std::size_t i = 0; i < factors_.size(); ++i) factors_[i].print(os, "  f" + std::to_string(i));
}

bool FactorGraph::equals(const FactorGraph& other, double tol) const {
  if (vars_.size() != other.vars_.size() || factors_.size() != other.factors_.size()) return false;
  for (std::size_t i = 0; i < vars_.size(); ++i)
    if (!vars_[i].equals(other.vars_[i])) return false;
  for (std::size_t i = 0; i < factors_.size(); ++i)
    if (!factors_[i].equals(other.factors_[i], tol)) return false;
  return true;
}

std::ostream& operator<<(std::ostream& os, const FactorGraph& g) {
  g.print(os);
  return os;
}

}  // namespace loci
