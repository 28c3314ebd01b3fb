// The interaction (moral) graph of a factor graph: one node per variable, an edge
// between two variables whenever some factor holds both. Elimination orderings and the
// junction tree's cliques are computed on it.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

class InteractionGraph {
 public:
  InteractionGraph() = default;
  // An edgeless graph on n nodes.
  explicit InteractionGraph(std::size_t n) : adj_(n) {}
  explicit InteractionGraph(const FactorGraph& g);

  // Adds the undirected edge {a, b} (a != b); duplicates are ignored.
  void addEdge(VarId a, VarId b);

  std::size_t numNodes() const { return adj_.size(); }
  std::size_t numEdges() const;
  // Neighbours of v, sorted ascending.
  const std::vector<VarId>& neighbors(VarId v) const { return adj_[v]; }
  bool adjacent(VarId a, VarId b) const;

  void print(std::ostream& os) const;
  bool equals(const InteractionGraph& other) const { return adj_ == other.adj_; }

 private:
  std::vector<std::vector<VarId>> adj_;
};

std::ostream& operator<<(std::ostream& os, const InteractionGraph& g);

}  // namespace loci
