#include "engine/graph/interaction_graph.h"

#include <algorithm>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

InteractionGraph::InteractionGraph(const FactorGraph& g) : adj_(g.numVariables()) {
  // Collect both directions of every scope pair, then sort and deduplicate once.
  for (const Factor& f : g.factors()) {
    const auto& vs = f.vars();
    for (std::size_t i = 0; i < vs.size(); ++i)
      for (std::size_t j = 0; j < vs.size(); ++j)
        if (i != j) adj_[vs[i]].push_back(vs[j]);
  }
  for (auto& a : adj_) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
  }
}

void InteractionGraph::addEdge(VarId a, VarId b) {
  LOCI_REQUIRE(a < adj_.size() && b < adj_.size(), "interaction graph: node out of range");
  LOCI_REQUIRE(a != b, "interaction graph: self loop");
  for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}}) {
    auto& n = adj_[x];
    auto it = std::lower_bound(n.begin(), n.end(), y);
    if (it == n.end() || *it != y) n.insert(it, y);
  }
}

std::size_t InteractionGraph::numEdges() const {
  std::size_t twice = 0;
  for (const auto& a : adj_) twice += a.size();
  return twice / 2;
}

bool InteractionGraph::adjacent(VarId a, VarId b) const {
  LOCI_REQUIRE(a < adj_.size() && b < adj_.size(), "interaction graph: node out of range");
  return std::binary_search(adj_[a].begin(), adj_[a].end(), b);
}

void InteractionGraph::print(std::ostream& os) const {
  os << "InteractionGraph: " << numNodes() << " nodes, " << numEdges() << " edges\n";
  for (std::size_t v = 0; v < adj_.size(); ++v) {
    os << "  " << v << ":";
    for (VarId u : adj_[v]) os << " " << u;
    os << "\n";
  }
}

std::ostream& operator<<(std::ostream& os, const InteractionGraph& g) {
  g.print(os);
  return os;
}

}  // namespace loci
