#include "engine/exact/clique_tree.h"

#include <algorithm>
#include <numeric>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

CliqueTree::CliqueTree(const FactorGraph& g, const EliminationOrder& eo) {
  const auto& order = eo.order();
  const std::size_t n = order.size();
  LOCI_REQUIRE(n == g.numVariables(), "clique tree: the order does not match the graph");
  const InteractionGraph ig(g);
  const auto later = EliminationOrder::laterNeighbors(ig, order);
  const auto cards = g.cards();

  // rep[k]: the node holding step k; bottom/top: first and last step of each node's chain.
  std::vector<std::size_t> rep(n, kNone), bottom, top;
  std::vector<std::vector<std::size_t>> children(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t absorb = kNone;
    for (std::size_t c : children[k])
      if (later[c].size() == later[k].size() + 1) {
        absorb = c;
        break;
      }
    if (absorb != kNone) {
      rep[k] = rep[absorb];
      top[rep[k]] = k;
    } else {
      rep[k] = bottom.size();
      bottom.push_back(k);
      top.push_back(k);
    }
    if (!later[k].empty()) children[later[k].front()].push_back(k);
  }
  // Post-order: by the chain's last step (a parent's steps all come later).
  std::vector<std::size_t> byTop(bottom.size());
  std::iota(byTop.begin(), byTop.end(), 0);
  std::sort(byTop.begin(), byTop.end(), [&](std::size_t a, std::size_t b) { return top[a] < top[b]; });
  std::vector<std::size_t> index(bottom.size());
  for (std::size_t i = 0; i < byTop.size(); ++i) index[byTop[i]] = i;

  nodes_.resize(bottom.size());
  home_.assign(n, kNone);
  for (std::size_t r = 0; r < bottom.size(); ++r) {
    Node& node = nodes_[index[r]];
    const std::size_t b = bottom[r], t = top[r];
    std::vector<std::size_t> positions{b};
    positions.insert(positions.end(), later[b].begin(), later[b].end());
    for (std::size_t p : positions) {
      const VarId v = order[p];
      node.vars.push_back(v);
      node.cards.push_back(cards[v]);
      node.size = node.size * cards[v];  // the caller checked the size estimate
      if (p <= t) {
        ++node.numOwn;
        node.ownSize *= cards[v];
        home_[v] = index[r];
      }
    }
    if (!later[t].empty()) node.parent = index[rep[later[t].front()]];
  }
  // Factors go to the node of their earliest-eliminated variable.
  std::vector<std::size_t> pos(n);
  for (std::size_t k = 0; k < n; ++k) pos[order[k]] = k;
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor& f = g.factor(a);
    if (f.arity() == 0) {
      constants_.push_back(a);
      continue;
    }
    std::size_t first = n;
    for (VarId v : f.vars()) first = std::min(first, pos[v]);
    nodes_[index[rep[first]]].factors.push_back(a);
  }
}

std::size_t CliqueTree::totalEntries() const {
  std::size_t t = 0;
  for (const Node& node : nodes_) t += node.size;
  return t;
}

void CliqueTree::print(std::ostream& os) const {
  os << "CliqueTree: " << nodes_.size() << " nodes, " << totalEntries() << " entries\n";
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Node& node = nodes_[i];
    os << "  " << i << ": {";
    for (std::size_t k = 0; k < node.vars.size(); ++k)
      os << (k ? (k == node.numOwn ? " | " : ", ") : (node.numOwn == 0 ? "| " : "")) << node.vars[k];
    os << "} parent " << (node.parent == kNone ? std::string("-") : std::to_string(node.parent)) << ", "
       << node.factors.size() << " factors\n";
  }
}

std::ostream& operator<<(std::ostream& os, const CliqueTree& t) {
  t.print(os);
  return os;
}

}  // namespace loci
