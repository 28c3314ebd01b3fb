#include "engine/exact/clique_groups.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace loci::jt {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Entries of a product table that is multiplied into a clique of `size` entries.
std::size_t pieceCap(std::size_t size) { return std::clamp<std::size_t>(size / 64, 256, std::size_t{1} << 18); }

// The factors are multiplied together (log space) and laid out in the clique's order.
Piece makePiece(const std::vector<const Factor*>& factors, const std::vector<VarId>& cliqueVars,
                const std::vector<std::size_t>& cliqueCards) {
  Factor prod = Factor::scalar(0.0, Space::Log);
  for (const Factor* f : factors) prod = prod * f->toLog();
  Piece p;
  for (std::size_t i = 0; i < cliqueVars.size(); ++i)
    if (prod.contains(cliqueVars[i])) {
      p.vars.push_back(cliqueVars[i]);
      p.cards.push_back(cliqueCards[i]);
    }
  p.log.assign(prod.size(), 0.0);
  scatter(TableWalk(p.cards, stridesIn(p.vars, prod.vars(), prod.cards())), p.log.data(), prod.values().data(),
          [](double& x, double v) { x = v; });
  const double mx = prod.maxValue();
  if (mx == kNegInf) {
    p.allZero = true;
    return p;
  }
  p.logMax = mx;
  p.linear.resize(p.log.size());
  double mn = 0.0;
  for (std::size_t i = 0; i < p.log.size(); ++i) {
    const double v = p.log[i] == kNegInf ? kNegInf : p.log[i] - mx;
    p.log[i] = v;
    p.linear[i] = v == kNegInf ? 0.0 : std::exp(v);
    if (v != kNegInf) mn = std::min(mn, v);
  }
  p.logRange = -mn;
  p.walk = TableWalk(cliqueCards, stridesIn(cliqueVars, p.vars, p.cards));
  return p;
}

// Splits the items `ids` (factors or children) of a clique into groups: items are taken
// by the last clique position of their variables (scopeOf(id)), ties by id, and an item
// starts a new group when adding it would grow the group's table (over the union of
// the variables) beyond pieceCap or the item's own table size (sizeOf(id)).
template <class ScopeOf, class SizeOf>
std::vector<std::vector<std::size_t>> groupByLastVariable(const CliqueTree::Node& node,
                                                          const std::vector<std::size_t>& ids, ScopeOf scopeOf,
                                                          SizeOf sizeOf) {
  const std::size_t cap = pieceCap(node.size);
  auto posOf = [&](VarId v) {
    return static_cast<std::size_t>(std::find(node.vars.begin(), node.vars.end(), v) - node.vars.begin());
  };
  std::vector<std::pair<std::size_t, std::size_t>> byLast;  // (last position, id)
  for (std::size_t id : ids) {
    std::size_t last = 0;
    for (VarId v : scopeOf(id)) last = std::max(last, posOf(v));
    byLast.emplace_back(last, id);
  }
  std::sort(byLast.begin(), byLast.end());
  std::vector<std::vector<std::size_t>> groups;
  std::vector<std::size_t> group;
  std::vector<char> in(node.vars.size(), 0);
  std::size_t groupSize = 1;
  auto flush = [&]() {
    if (group.empty()) return;
    groups.push_back(std::move(group));
    group.clear();
    std::fill(in.begin(), in.end(), 0);
    groupSize = 1;
  };
  for (auto [last, id] : byLast) {
    const auto& scope = scopeOf(id);
    std::size_t grown = groupSize;
    for (VarId v : scope)
      if (!in[posOf(v)]) grown *= node.cards[posOf(v)];
    if (!group.empty() && grown > std::max(cap, sizeOf(id))) {
      flush();
      grown = sizeOf(id);
    }
    group.push_back(id);
    for (VarId v : scope) in[posOf(v)] = 1;
    groupSize = grown;
  }
  flush();
  return groups;
}

}  // namespace

std::vector<VarId> separatorVars(const CliqueTree::Node& n) {
  return {n.vars.begin() + static_cast<std::ptrdiff_t>(n.numOwn), n.vars.end()};
}
std::vector<std::size_t> separatorCards(const CliqueTree::Node& n) {
  return {n.cards.begin() + static_cast<std::ptrdiff_t>(n.numOwn), n.cards.end()};
}

std::vector<Piece> makePieces(const FactorGraph& g, const CliqueTree::Node& node) {
  const auto groups = groupByLastVariable(
      node, node.factors, [&](std::size_t a) -> const std::vector<VarId>& { return g.factor(a).vars(); },
      [&](std::size_t a) { return g.factor(a).size(); });
  std::vector<Piece> pieces;
  std::vector<const Factor*> factors;
  for (const auto& group : groups) {
    factors.clear();
    for (std::size_t a : group) factors.push_back(&g.factor(a));
    pieces.push_back(makePiece(factors, node.vars, node.cards));
  }
  return pieces;
}

std::vector<Inbox> makeInboxes(const std::vector<CliqueTree::Node>& nodes, std::size_t p,
                               const std::vector<std::size_t>& children) {
  const auto& node = nodes[p];
  const auto groups = groupByLastVariable(
      node, children, [&](std::size_t c) { return separatorVars(nodes[c]); },
      [&](std::size_t c) { return nodes[c].separatorSize(); });
  std::vector<Inbox> out;
  std::vector<char> in(node.vars.size(), 0);
  for (const auto& group : groups) {
    Inbox box;
    box.children = group;
    std::fill(in.begin(), in.end(), 0);
    for (std::size_t c : group)
      for (VarId v : separatorVars(nodes[c]))
        in[static_cast<std::size_t>(std::find(node.vars.begin(), node.vars.end(), v) - node.vars.begin())] = 1;
    for (std::size_t i = 0; i < node.vars.size(); ++i)
      if (in[i]) {
        box.vars.push_back(node.vars[i]);
        box.cards.push_back(node.cards[i]);
        box.size *= node.cards[i];
      }
    if (box.children.size() > 1) {
      box.intoClique = TableWalk(node.cards, stridesIn(node.vars, box.vars, box.cards));
      for (std::size_t c : box.children)
        box.fromChild.emplace_back(box.cards, stridesIn(box.vars, separatorVars(nodes[c]), separatorCards(nodes[c])));
    }
    out.push_back(std::move(box));
  }
  return out;
}

}  // namespace loci::jt
