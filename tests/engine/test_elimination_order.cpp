#include "engine/exact/elimination_order.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "engine/exact/clique_tree.h"
#include "engine/base/error.h"
#include "engine/graph/interaction_graph.h"
#include "tests/support/random_models.h"

namespace loci {
namespace {

const std::vector<Ordering> kHeuristics{Ordering::Amd, Ordering::Camd, Ordering::MinFill, Ordering::MinDegree,
                                        Ordering::MinWeight};

// Independent cost: eliminate on an explicit adjacency matrix with fill-in.
EliminationCost bruteCost(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                          const std::vector<VarId>& order) {
  const std::size_t n = g.numNodes();
  std::vector<std::vector<char>> adj(n, std::vector<char>(n, 0));
  for (VarId v = 0; v < n; ++v)
    for (VarId u : g.neighbors(v)) adj[v][u] = 1;
  std::vector<char> gone(n, 0);
  EliminationCost c;
  for (VarId v : order) {
    std::vector<VarId> nb;
    for (VarId u = 0; u < n; ++u)
      if (!gone[u] && adj[v][u]) nb.push_back(u);
    double entries = static_cast<double>(cards[v]);
    for (VarId u : nb) entries *= static_cast<double>(cards[u]);
    c.width = std::max(c.width, nb.size());
    c.maxCliqueEntries = std::max(c.maxCliqueEntries, entries);
    c.totalEntries += entries;
    for (VarId a : nb)
      for (VarId b : nb)
        if (a != b) adj[a][b] = 1;
    gone[v] = 1;
  }
  return c;
}

TEST(InteractionGraph, ConnectsScopes) {
  testing::RandomModels rm(1);
  const FactorGraph g = rm.grid(3, 3);
  const InteractionGraph ig(g);
  EXPECT_EQ(ig.numEdges(), 12u);
  EXPECT_TRUE(ig.adjacent(0, 1));
  EXPECT_TRUE(ig.adjacent(0, 3));
  EXPECT_FALSE(ig.adjacent(0, 4));
  for (VarId v = 0; v < 9; ++v)
    for (VarId u : ig.neighbors(v)) EXPECT_TRUE(ig.adjacent(u, v));
}

TEST(EliminationOrder, PermutationsWithCorrectCostAndBestIsBest) {
  testing::RandomModelOptions o;
  o.maxCard = 4;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = seed % 3 == 0 ? rm.grid(4, 5) : rm.dense(14, 14, 3);
    const InteractionGraph ig(g);
    const auto cards = g.cards();
    double bestOfAll = 1e300;
    for (Ordering h : kHeuristics) {
      EliminationOrderParams p;
      p.method = h;
      const EliminationOrder eo = EliminationOrder::compute(ig, cards, p);
      std::vector<VarId> sorted = eo.order();
      std::sort(sorted.begin(), sorted.end());
      std::vector<VarId> ids(g.numVariables());
      std::iota(ids.begin(), ids.end(), 0);
      EXPECT_EQ(sorted, ids) << toString(h) << " is not a permutation";
      EXPECT_TRUE(eo.cost().equals(bruteCost(ig, cards, eo.order()))) << toString(h);
      bestOfAll = std::min(bestOfAll, eo.cost().totalEntries);
    }
    const EliminationOrder best = EliminationOrder::compute(ig, cards);
    EXPECT_LE(best.cost().totalEntries, bestOfAll * (1 + 1e-12)) << "seed " << seed;
  }
}

TEST(EliminationOrder, BitsetAndListGreedyAgree) {
  testing::RandomModelOptions o;
  o.maxCard = 4;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = seed % 2 ? rm.grid(6, 7) : rm.dense(70, 60, 3);  // 70 nodes: two bitset words
    const InteractionGraph ig(g);
    for (Ordering h : {Ordering::MinFill, Ordering::MinDegree, Ordering::MinWeight}) {
      EliminationOrderParams bitset, lists;
      bitset.method = lists.method = h;
      lists.bitsetMaxVariables = 0;
      EXPECT_EQ(EliminationOrder::compute(ig, g.cards(), bitset).order(),
                EliminationOrder::compute(ig, g.cards(), lists).order())
          << toString(h) << " seed " << seed;
    }
  }
}

TEST(EliminationOrder, TreesHaveWidthOne) {
  testing::RandomModels rm(5);
  const FactorGraph g = rm.tree(30);
  for (Ordering h : kHeuristics) {
    EliminationOrderParams p;
    p.method = h;
    p.camdGroups.assign(g.numVariables(), 0);  // unconstrained: by default CAMD orders by cardinality
    EXPECT_EQ(EliminationOrder::compute(InteractionGraph(g), g.cards(), p).cost().width, 1u) << toString(h);
  }
}

TEST(EliminationOrder, RejectsNonPermutations) {
  const InteractionGraph ig(3);
  EXPECT_THROW(EliminationOrder::estimate(ig, {2, 2, 2}, {0, 1, 1}), InvalidArgument);
  EXPECT_THROW(EliminationOrder::estimate(ig, {2, 2, 2}, {0, 1}), InvalidArgument);
}

TEST(EliminationOrder, CamdHonoursGroups) {
  testing::RandomModels rm(8);
  const FactorGraph g = rm.grid(4, 4);
  EliminationOrderParams p;
  p.method = Ordering::Camd;
  p.camdGroups.assign(16, 1);
  for (VarId v : {0u, 5u, 10u, 15u}) p.camdGroups[v] = 0;  // these first
  const EliminationOrder eo = EliminationOrder::compute(InteractionGraph(g), g.cards(), p);
  const std::set<VarId> first(eo.order().begin(), eo.order().begin() + 4);
  EXPECT_EQ(first, (std::set<VarId>{0, 5, 10, 15}));
}

// The clique tree is a junction tree: every factor fits its node, the separator is
// the intersection with the parent, and each variable's nodes form a connected subtree.
TEST(CliqueTree, RunningIntersectionAndFactorPlacement) {
  testing::RandomModelOptions o;
  o.maxCard = 3;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    testing::RandomModels rm(seed, o);
    const FactorGraph g = rm.dense(12, 12, 3);
    const EliminationOrder eo = EliminationOrder::compute(InteractionGraph(g), g.cards());
    const CliqueTree t(g, eo);
    const auto& nodes = t.nodes();
    std::size_t assigned = t.constantFactors().size();
    for (std::size_t c = 0; c < nodes.size(); ++c) {
      const auto& n = nodes[c];
      const std::set<VarId> vs(n.vars.begin(), n.vars.end());
      for (std::size_t a : n.factors)
        for (VarId v : g.factor(a).vars()) EXPECT_TRUE(vs.count(v)) << "factor " << a << " outside node " << c;
      assigned += n.factors.size();
      if (n.parent == CliqueTree::kNone) continue;
      EXPECT_GT(n.parent, c);  // post-order
      const auto& p = nodes[n.parent];
      const std::set<VarId> pv(p.vars.begin(), p.vars.end());
      std::set<VarId> inter;
      for (VarId v : n.vars)
        if (pv.count(v)) inter.insert(v);
      const std::set<VarId> sep(n.vars.begin() + static_cast<std::ptrdiff_t>(n.numOwn), n.vars.end());
      EXPECT_EQ(inter, sep);
      // No node is a subset of its parent (non-maximal cliques were absorbed).
      EXPECT_LT(sep.size(), n.vars.size());
    }
    EXPECT_EQ(assigned, g.numFactors());
    // Each variable: its nodes minus their number of internal tree edges = 1 component.
    for (VarId v = 0; v < g.numVariables(); ++v) {
      std::size_t count = 0, edges = 0;
      for (std::size_t c = 0; c < nodes.size(); ++c) {
        const auto& n = nodes[c];
        if (std::find(n.vars.begin(), n.vars.end(), v) == n.vars.end()) continue;
        ++count;
        if (n.parent != CliqueTree::kNone) {
          const auto& pv = nodes[n.parent].vars;
          if (std::find(pv.begin(), pv.end(), v) != pv.end()) ++edges;
        }
      }
      EXPECT_EQ(count - edges, 1u) << "variable " << v;
      EXPECT_EQ(t.home(v) < nodes.size(), true);
    }
  }
}

}  // namespace
}  // namespace loci
