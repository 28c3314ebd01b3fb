#include "engine/exact/clique_tables.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "engine/base/thread_pool.h"

namespace loci::jt {

CliqueTables::CliqueTables(const FactorGraph& g, const CliqueTree& tree) : g_(g), nodes_(tree.nodes()) {
  const std::size_t n = nodes_.size();
  offset_.resize(n + 1, 0);
  for (std::size_t c = 0; c < n; ++c) offset_[c + 1] = offset_[c] + nodes_[c].size;
  pool_ = HugeBuffer(offset_.back());  // every entry is written before it is read
  sepOffset_.resize(n + 1, 0);
  for (std::size_t c = 0; c < n; ++c)
    sepOffset_[c + 1] = sepOffset_[c] + (nodes_[c].parent == CliqueTree::kNone ? 0 : nodes_[c].separatorSize());
  seps_ = HugeBuffer(sepOffset_.back());
  up_.resize(n);
  pieces_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    const auto& node = nodes_[c];
    pieces_[c] = makePieces(g, node);
    if (node.parent == CliqueTree::kNone) continue;
    const auto& par = nodes_[node.parent];
    up_[c] = TableWalk(par.cards, stridesIn(par.vars, separatorVars(node), separatorCards(node)));
  }
  children_.resize(n);
  for (std::size_t c = 0; c < n; ++c)
    if (nodes_[c].parent != CliqueTree::kNone) children_[nodes_[c].parent].push_back(c);
  fused_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    std::vector<std::vector<std::size_t>> strides;
    for (const Piece& p : pieces_[c]) strides.push_back(stridesIn(nodes_[c].vars, p.vars, p.cards));
    for (std::size_t ch : children_[c])
      strides.push_back(stridesIn(nodes_[c].vars, separatorVars(nodes_[ch]), separatorCards(nodes_[ch])));
    // Up to a dozen tables; hubs with many children use the grouped messages instead.
    if (strides.size() >= 2 && strides.size() <= 12) fused_[c] = FusedProduct(nodes_[c].cards, strides);
  }
  inbox_.resize(n);
  for (std::size_t c = 0; c < n; ++c) {
    inbox_[c] = makeInboxes(nodes_, c, children_[c]);
    for (const Inbox& box : inbox_[c]) maxInbox_ = std::max(maxInbox_, box.children.size() > 1 ? box.size : 0);
  }
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  for (std::size_t a : tree.constantFactors()) {
    const double v = g.factor(a).toLog()[0];
    constantsZero_ = constantsZero_ || v == kNegInf;
    constantsLog_ += v == kNegInf ? 0.0 : v;
  }
}

void CliqueTables::forEachLevel(bool byHeight, ThreadPool& pool,
                                const std::function<void(std::size_t, std::size_t)>& fn) const {
  const std::size_t n = nodes_.size();
  std::vector<std::size_t> level(n, 0);
  std::size_t top = 0;
  if (byHeight) {
    for (std::size_t c = 0; c < n; ++c)  // children before parents
      if (nodes_[c].parent != CliqueTree::kNone) level[nodes_[c].parent] = std::max(level[nodes_[c].parent], level[c] + 1);
  } else {
    for (std::size_t c = n; c-- > 0;)
      if (nodes_[c].parent != CliqueTree::kNone) level[c] = level[nodes_[c].parent] + 1;
  }
  for (std::size_t l : level) top = std::max(top, l);
  std::vector<std::vector<std::size_t>> levels(n == 0 ? 0 : top + 1);
  for (std::size_t c = 0; c < n; ++c) levels[level[c]].push_back(c);
  for (const auto& cl : levels) {
    // A few contiguous chunks per thread: cheap to hand out, and uneven cliques balance.
    const std::size_t chunks = std::min(cl.size(), 4 * pool.threads());
    if (chunks <= 1) {
      for (std::size_t c : cl) {
        fn(c, 0);
        done(c);
      }
      continue;
    }
    pool.run(chunks, [&](std::size_t k, std::size_t w) {
      for (std::size_t i = k * cl.size() / chunks; i < (k + 1) * cl.size() / chunks; ++i) fn(cl[i], w);
    });
    for (std::size_t c : cl) done(c);  // here, not in the workers: one thread calls back
  }
}

void CliqueTables::marginals(std::vector<std::vector<MarginalTarget*>>& perNode) {
  for (std::size_t c = 0; c < nodes_.size(); ++c)
    MarginalServer(pool_.data(), offset_[c]).serve(table(c), nodes_[c].vars, nodes_[c].cards, std::move(perNode[c]));
}

}  // namespace loci::jt
