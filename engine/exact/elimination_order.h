// Variable elimination orderings on the interaction graph, and their cost.
//
// Eliminating x_{o(0)}, x_{o(1)}, ... in turn creates the cliques
//   K_k = {o(k)} ∪ {later neighbours of o(k) in the graph filled by the earlier steps},
// whose tables the junction tree stores. The cost of an order is its induced width
// (max |K_k| - 1), its largest clique table (max_k prod_{v in K_k} card(v)) and the total
// of all clique tables; both counts are kept as doubles so huge models do not overflow.
//
// Heuristics: AMD and CAMD from SuiteSparse (approximate minimum degree, unweighted;
// CAMD with constraint groups, by default fewer states eliminated first) and greedy
// min-fill (fewest fill edges, ties by clique weight), min-degree and min-weight
// (smallest clique table). Best runs them all and keeps the smallest total.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "engine/graph/interaction_graph.h"

namespace loci {

enum class Ordering { Amd, Camd, MinFill, MinDegree, MinWeight, Best };
std::string toString(Ordering o);

struct EliminationCost {
  std::size_t width = 0;         // induced width: largest clique size minus one
  double maxCliqueEntries = 1;   // entries of the largest clique table
  double totalEntries = 0;       // sum of the clique table entries over all steps

  void print(std::ostream& os) const;
  bool equals(const EliminationCost& other) const;
};

struct EliminationOrderParams {
  Ordering method = Ordering::Best;
  // CAMD constraint group per variable (lower groups are eliminated first). Empty:
  // grouped by cardinality, fewer states first.
  std::vector<int> camdGroups;
  // The greedy heuristics cost O(n * degree^3); Best skips them on larger graphs and
  // an explicit request throws ModelTooLarge.
  std::size_t greedyMaxVariables = 20000;
  // Up to this many variables the greedy heuristics keep the graph as bitsets
  // (n^2 / 8 bytes); above, as sorted neighbour lists. Both give the same order.
  std::size_t bitsetMaxVariables = 4096;
  // Best: orders whose largest clique exceeds this are used only when no candidate
  // fits, and a greedy candidate stops at its first such clique (or one above the best
  // total so far). The junction tree sets its table limit here, so a model far too
  // wide for exact inference is refused quickly.
  double giveUpAboveEntries = std::numeric_limits<double>::infinity();
};

class EliminationOrder {
 public:
  using Params = EliminationOrderParams;

  EliminationOrder() = default;
  // An order given by the caller (a permutation of 0..n-1), costed on g.
  EliminationOrder(const InteractionGraph& g, const std::vector<std::size_t>& cards, std::vector<VarId> order,
                   Ordering method);

  static EliminationOrder compute(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                                  const Params& p);
  static EliminationOrder compute(const InteractionGraph& g, const std::vector<std::size_t>& cards) {
    return compute(g, cards, Params{});
  }

  // Width, largest table and total entries of eliminating in `order`, without tables.
  static EliminationCost estimate(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                                  const std::vector<VarId>& order);
  // For each step k, the positions (indices into `order`, ascending) of K_k \ {o(k)}.
  static std::vector<std::vector<std::uint32_t>> laterNeighbors(const InteractionGraph& g,
                                                                const std::vector<VarId>& order);

  const std::vector<VarId>& order() const { return order_; }
  Ordering method() const { return method_; }
  const EliminationCost& cost() const { return cost_; }

  void print(std::ostream& os) const;
  bool equals(const EliminationOrder& other) const { return order_ == other.order_ && method_ == other.method_; }

 private:
  std::vector<VarId> order_;
  Ordering method_ = Ordering::Amd;
  EliminationCost cost_;
};

std::ostream& operator<<(std::ostream& os, const EliminationOrder& o);

}  // namespace loci
