// The cliques of an elimination order arranged as a tree (the junction tree's shape).
//
// Step k of the order creates K_k = {o(k)} ∪ later neighbours; its parent in the
// elimination tree is the earliest-eliminated of those neighbours. A clique that is a
// subset of a child's clique (|K_child| = |K_k| + 1) is not maximal and is absorbed into
// that child, so each node holds a chain of eliminated ("own") variables plus its
// separator with the parent, S = later neighbours of the chain's last step. This is a
// junction tree: separators are exactly the shared variables (running intersection).
//
// Each node lists its variables by elimination position, so its own variables come
// first and the separator last: the table of a node is a [separator][own] array, and the
// message to the parent is a sum (or max) over contiguous blocks. Nodes are stored
// children before parents (post-order); roots (one per connected component) have no
// parent. Each factor of the graph is assigned to the node of its earliest-eliminated
// variable, whose clique holds its whole scope; empty-scope factors to none.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <limits>
#include <vector>

#include "engine/exact/elimination_order.h"
#include "engine/graph/factor_graph.h"

namespace loci {

class CliqueTree {
 public:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  struct Node {
    std::vector<VarId> vars;         // by elimination position: own variables, then separator
    std::vector<std::size_t> cards;  // of vars
    std::size_t numOwn = 0;          // the first numOwn variables are eliminated here
    std::size_t size = 1;            // table entries
    std::size_t ownSize = 1;         // entries over the own variables: block length
    std::size_t parent = kNone;      // index of the parent node
    std::vector<std::size_t> factors;  // factors assigned here

    std::size_t separatorSize() const { return size / ownSize; }
  };

  CliqueTree(const FactorGraph& g, const EliminationOrder& order);

  const std::vector<Node>& nodes() const { return nodes_; }
  // Factors with an empty scope (constants).
  const std::vector<std::size_t>& constantFactors() const { return constants_; }
  // Index of the node where v is eliminated.
  std::size_t home(VarId v) const { return home_[v]; }
  std::size_t totalEntries() const;

  void print(std::ostream& os) const;

 private:
  std::vector<Node> nodes_;
  std::vector<std::size_t> constants_;
  std::vector<std::size_t> home_;
};

std::ostream& operator<<(std::ostream& os, const CliqueTree& t);

}  // namespace loci
