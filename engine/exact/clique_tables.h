// Internal to the junction tree, not a public header: the clique tables of a clique tree
// in one pool of memory, with everything precomputed to fill them (factor pieces, child
// groups, walks, fused products), and the passes over them. The algorithm is described
// in junction_tree.h.
//
// Units: clique_tables.cpp (the plan of tables and memory, marginals),
// clique_tables_sum_product.cpp (collect and distribute), clique_tables_max_product.cpp
// (max-product collect and traceback).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "engine/exact/clique_groups.h"
#include "engine/exact/clique_tree.h"
#include "engine/exact/fused_product.h"
#include "engine/exact/huge_buffer.h"
#include "engine/exact/marginal_server.h"
#include "engine/exact/table_walk.h"
#include "engine/graph/factor_graph.h"

namespace loci {
class ThreadPool;
}

namespace loci::jt {

class CliqueTables {
 public:
  // Plans every table of tree for g and allocates their memory (not initialised).
  CliqueTables(const FactorGraph& g, const CliqueTree& tree);

  // Sum-product: after it every table is its clique's normalised joint marginal. Returns
  // false when Z = 0. With a pool of more than one thread, the cliques of one height
  // (collect) or depth (distribute) run in parallel: they are roots of disjoint
  // subtrees, each writes only its own tables (distribute: its children's), and every
  // clique does the same arithmetic as serially, so the result is the same bit for bit.
  bool sumProduct(double& logZ, ThreadPool* pool = nullptr);
  // Max-product collect and traceback. Returns false when every assignment is impossible.
  bool maxProduct(std::vector<std::size_t>& assignment);
  // Marginals over each target's scope (after sumProduct), clique by clique in table
  // order: the tables of the cliques already served become scratch space. Destroys the
  // tables.
  void marginals(std::vector<std::vector<MarginalTarget*>>& perNode);
  // Clique c's table (after sumProduct, before marginals): its joint marginal, laid out
  // as CliqueTree documents. Safe to read from several threads at once.
  const double* cliqueTable(std::size_t c) const { return pool_.data() + offset_[c]; }
  // Called on the calling thread with the table entries of the cliques just done, after
  // each clique of a serial pass (each level of a parallel one) of sumProduct's collect
  // and distribute and of maxProduct's collect.
  void onProgress(std::function<void(std::size_t entries)> f) { progress_ = std::move(f); }

 private:
  double* table(std::size_t c) { return pool_.data() + offset_[c]; }
  void done(std::size_t c) const {
    if (progress_) progress_(nodes_[c].size);
  }
  double* separator(std::size_t c) { return seps_.data() + sepOffset_[c]; }

  // Scratch of one thread in the sum-product passes.
  struct Scratch {
    std::vector<double> box;  // a group of messages
    HugeBuffer fresh;         // one separator
  };
  // Calls fn(c, worker) for every clique, level by level (byHeight: leaves first;
  // otherwise by depth, roots first), the cliques of a level in parallel on pool.
  void forEachLevel(bool byHeight, ThreadPool& pool, const std::function<void(std::size_t, std::size_t)>& fn) const;

  // Sum-product steps (clique_tables_sum_product.cpp).
  bool collect(std::vector<double>& rootTotal, std::vector<Scratch>& scratch, ThreadPool* pool);
  bool collectNode(std::size_t c, std::vector<double>& rootTotal, Scratch& s);
  void distribute(const std::vector<double>& rootTotal, std::vector<Scratch>& scratch, ThreadPool* pool);
  void distributeNode(std::size_t p, const std::vector<double>& rootTotal, Scratch& s);
  bool fusable(std::size_t c) const;
  bool initFused(std::size_t c);
  bool initSum(std::size_t c);
  bool absorbChildren(std::size_t c, std::vector<double>& box);
  bool sendUp(std::size_t c);
  void update(std::size_t c, const double* fresh);
  void rescale(std::size_t c, double mx);
  // Max-product steps (clique_tables_max_product.cpp).
  bool maxCollect();
  bool traceback(std::vector<std::size_t>& assignment);

  const FactorGraph& g_;
  const std::vector<CliqueTree::Node>& nodes_;
  std::vector<std::size_t> offset_;
  HugeBuffer pool_;                         // all clique tables
  std::vector<std::size_t> sepOffset_;
  HugeBuffer seps_;                         // collect messages (normalised)
  std::vector<TableWalk> up_;               // parent table -> this node's separator
  std::vector<std::vector<Piece>> pieces_;  // each node's factors, grouped
  std::vector<std::vector<Inbox>> inbox_;   // each node's children, grouped
  std::vector<std::vector<std::size_t>> children_;
  std::vector<FusedProduct> fused_;         // pieces and children in one pass (large cliques)
  std::vector<double> sepRange_;            // log(max / smallest nonzero) of each message
  std::size_t maxInbox_ = 0;
  double constantsLog_ = 0.0;               // empty-scope factors
  bool constantsZero_ = false;
  std::vector<double> scale_;               // log of each table's removed scale
  std::vector<double> sepMax_;              // their removed scale
  std::function<void(std::size_t)> progress_;
};

}  // namespace loci::jt
