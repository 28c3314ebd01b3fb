// The LWF chain-graph structure of a grounding (internal to the Grounder,
// dsl/ground/grounder.h): which ground factors are directed and which undirected, the
// chain components in topological order (GroundModel::components), and the exact
// 1/Z(x_pa) factor of every chain component that has parents (normaliserTable, which
// learning also uses to recompute it for new parameter values).
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "dsl/ground/ground_model.h"
#include "dsl/semantic/model.h"

namespace loci::dsl {

class ChainComponents {
 public:
  explicit ChainComponents(const Model& m) : m_(m) {}

  // The structure of the next factor of the graph (one call per factor, in the graph's
  // order): `children | parents`, selfNormalised when it is a cpt, poisson or function
  // (Z = 1 when it is alone in its component). No children: no part in a component.
  void add(std::vector<VarId> children, std::vector<VarId> parents, bool selfNormalised);
  // An undirected factor (formulas, auxiliaries): its children are its scope, read from
  // the graph instead of copied, as these are the most numerous.
  void addUndirected();

  // Checks that no directed edge lies inside a chain component and that the components
  // form a DAG (GroundingError naming the factor's model line), then appends to g one
  // factor 1/Z(x_pa) per component tau with parents, Z(x_pa) = sum over x_tau of the
  // product of tau's factors, exactly (ModelTooLarge above maxStates joint states),
  // and fills g.components. Every factor of g must have been recorded. Returns the
  // number of factors added.
  std::size_t normalise(GroundModel& g, std::size_t maxStates) const;

  // 1/Z(x_pa) over `parents` for the component made of `factors` of g (a zero Z gives
  // 1: its rows are all zero already). ModelTooLarge above maxStates joint states.
  static Factor normaliserTable(const FactorGraph& g, const std::vector<std::size_t>& factors,
                                const std::vector<VarId>& parents, std::size_t maxStates);

 private:
  struct FactorLinks {
    std::vector<VarId> children, parents;
    bool selfNormalised = false;
    bool childrenAreScope = false;
  };

  struct Components;

  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const;
  const std::vector<VarId>& childrenOf(const GroundModel& g, std::size_t fi) const;
  // The components, refusing a directed edge inside one.
  Components components(const GroundModel& g) const;
  // Refuses a directed cycle between components; returns the component roots with
  // parents' components first.
  std::vector<VarId> topologicalOrder(const GroundModel& g, Components& cs) const;
  // Appends 1/Z(x_pa) of the component made of factors fs, with parents pa.
  void addNormaliser(GroundModel& g, const std::vector<std::size_t>& fs, const std::set<VarId>& pa,
                     std::size_t maxStates) const;

  const Model& m_;
  std::vector<FactorLinks> links_;
  bool anyParents_ = false;
};

}  // namespace loci::dsl
