#include "engine/exact/elimination_order.h"

#include <amd.h>
#include <camd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <ostream>
#include <set>
#include <tuple>

#include "engine/base/error.h"

namespace loci {

namespace {

// The symbolic elimination (elimination-tree form): the later neighbours of step k are
// its own later graph neighbours plus those of its children in the elimination tree
// (steps whose first later neighbour is k), minus k. Calls visit(k, S_k) in order;
// a child's set is dropped once merged unless `keep`.
void eliminateSymbolically(const InteractionGraph& g, const std::vector<VarId>& order, bool keep,
                           const std::function<void(std::size_t, const std::vector<std::uint32_t>&)>& visit,
                           std::vector<std::vector<std::uint32_t>>* kept) {
  const std::size_t n = order.size();
  LOCI_REQUIRE(n == g.numNodes(), "elimination order: order has " + std::to_string(n) + " entries, graph has " +
                                      std::to_string(g.numNodes()) + " nodes");
  LOCI_REQUIRE(n < UINT32_MAX, "elimination order: too many variables");
  std::vector<std::uint32_t> pos(n, UINT32_MAX);
  for (std::size_t k = 0; k < n; ++k) {
    LOCI_REQUIRE(order[k] < n && pos[order[k]] == UINT32_MAX, "elimination order: not a permutation");
    pos[order[k]] = static_cast<std::uint32_t>(k);
  }
  std::vector<std::vector<std::uint32_t>> sets(n);
  std::vector<std::vector<std::uint32_t>> children(n);
  std::vector<std::uint32_t> acc;
  for (std::size_t k = 0; k < n; ++k) {
    acc.clear();
    for (VarId u : g.neighbors(order[k]))
      if (pos[u] > k) acc.push_back(pos[u]);
    for (std::uint32_t c : children[k]) {
      for (std::uint32_t p : sets[c])
        if (p != k) acc.push_back(p);
      if (!keep) std::vector<std::uint32_t>().swap(sets[c]);
    }
    std::vector<std::uint32_t>().swap(children[k]);
    std::sort(acc.begin(), acc.end());
    acc.erase(std::unique(acc.begin(), acc.end()), acc.end());
    sets[k] = acc;
    if (!acc.empty()) children[acc.front()].push_back(static_cast<std::uint32_t>(k));
    visit(k, sets[k]);
  }
  if (kept) *kept = std::move(sets);
}

// The graph in compressed-column form (both triangles, no diagonal) for AMD/CAMD.
void toCsc(const InteractionGraph& g, std::vector<int>& ap, std::vector<int>& ai) {
  LOCI_REQUIRE(g.numNodes() < static_cast<std::size_t>(INT_MAX) && 2 * g.numEdges() < static_cast<std::size_t>(INT_MAX),
               "elimination order: graph too large for AMD");
  ap.assign(g.numNodes() + 1, 0);
  ai.clear();
  ai.reserve(2 * g.numEdges());
  for (VarId v = 0; v < g.numNodes(); ++v) {
    for (VarId u : g.neighbors(v)) ai.push_back(static_cast<int>(u));
    ap[v + 1] = static_cast<int>(ai.size());
  }
}

// AMD rejects a matrix without entries; any order of an edgeless graph is optimal.
std::vector<VarId> identityOrder(std::size_t n) {
  std::vector<VarId> o(n);
  std::iota(o.begin(), o.end(), 0);
  return o;
}

std::vector<VarId> amdOrder(const InteractionGraph& g) {
  if (g.numEdges() == 0) return identityOrder(g.numNodes());
  const int n = static_cast<int>(g.numNodes());
  std::vector<int> ap, ai, p(g.numNodes());
  toCsc(g, ap, ai);
  double control[AMD_CONTROL], info[AMD_INFO];
  amd_defaults(control);
  control[AMD_DENSE] = -1;  // no "dense row" shortcut: every variable takes part
  const int status = amd_order(n, ap.data(), ai.data(), p.data(), control, info);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED)
    throw Error("elimination order: amd_order failed with status " + std::to_string(status));
  return std::vector<VarId>(p.begin(), p.end());
}

std::vector<VarId> camdOrder(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                             const std::vector<int>& groupsIn) {
  if (g.numEdges() == 0) return identityOrder(g.numNodes());
  const int n = static_cast<int>(g.numNodes());
  std::vector<int> groups = groupsIn;
  if (groups.empty()) {
    std::vector<std::size_t> distinct = cards;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    groups.resize(cards.size());
    for (std::size_t v = 0; v < cards.size(); ++v)
      groups[v] = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), cards[v]) - distinct.begin());
  }
  LOCI_REQUIRE(groups.size() == g.numNodes(), "elimination order: CAMD needs one group per variable");
  // CAMD wants groups numbered 0..k-1 without gaps.
  {
    std::vector<int> distinct = groups;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    for (int& c : groups) c = static_cast<int>(std::lower_bound(distinct.begin(), distinct.end(), c) - distinct.begin());
  }
  std::vector<int> ap, ai, p(g.numNodes());
  toCsc(g, ap, ai);
  double control[CAMD_CONTROL], info[CAMD_INFO];
  camd_defaults(control);
  control[CAMD_DENSE] = -1;
  const int status = camd_order(n, ap.data(), ai.data(), p.data(), control, info, groups.data());
  if (status != CAMD_OK && status != CAMD_OK_BUT_JUMBLED)
    throw Error("elimination order: camd_order failed with status " + std::to_string(status));
  return std::vector<VarId>(p.begin(), p.end());
}

// Bits set in x, inline: without -mpopcnt (the portable Debian baseline) GCC makes
// __builtin_popcountll a libgcc call, which measured 17% of a scene run.
inline std::size_t bitCount(std::uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ULL);
  x = (x & 0x3333333333333333ULL) + ((x >> 2) & 0x3333333333333333ULL);
  x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0fULL;
  return static_cast<std::size_t>((x * 0x0101010101010101ULL) >> 56);
}

// The graph being eliminated, in the two forms greedyOrder() runs on. Each gives
//   degree(v), forEachNeighbor(v, f) (ascending), fill(v) (pairs of v's neighbours
//   that are not adjacent) and eliminate(v, nv) (nv := v's neighbours, ascending; they
//   become pairwise adjacent and v leaves the graph).
// Both list neighbours in the same order, so they give the same orders.

// Sorted neighbour lists: fill costs O(degree^2) merges.
class NeighborLists {
 public:
  explicit NeighborLists(const InteractionGraph& g) : adj_(g.numNodes()) {
    for (VarId v = 0; v < g.numNodes(); ++v) adj_[v] = g.neighbors(v);
  }

  std::size_t degree(VarId v) const { return adj_[v].size(); }
  template <class F>
  void forEachNeighbor(VarId v, F&& f) const {
    for (VarId a : adj_[v]) f(a);
  }
  double fill(VarId u) const {
    const auto& nu = adj_[u];
    std::size_t adjacentPairs = 0;  // counted twice
    for (VarId a : nu) {
      const auto& na = adj_[a];
      std::size_t i = 0, j = 0;
      while (i < nu.size() && j < na.size()) {
        if (nu[i] < na[j]) ++i;
        else if (na[j] < nu[i]) ++j;
        else { ++adjacentPairs; ++i; ++j; }
      }
    }
    const double d = static_cast<double>(nu.size());
    return d * (d - 1) / 2 - static_cast<double>(adjacentPairs) / 2;
  }
  void eliminate(VarId v, std::vector<VarId>& nv) {
    nv.assign(adj_[v].begin(), adj_[v].end());
    for (VarId a : nv) {
      // adj[a] := adj[a] ∪ nv \ {a, v}
      merged_.clear();
      std::set_union(adj_[a].begin(), adj_[a].end(), nv.begin(), nv.end(), std::back_inserter(merged_));
      merged_.erase(std::remove_if(merged_.begin(), merged_.end(), [&](VarId x) { return x == a || x == v; }),
                    merged_.end());
      adj_[a].swap(merged_);
    }
    std::vector<VarId>().swap(adj_[v]);
  }

 private:
  std::vector<std::vector<VarId>> adj_;
  std::vector<VarId> merged_;
};

// Dense bitsets (n <= a few thousand): fill counts are popcounts, so min-fill costs
// O(n * degree * n/64) instead of O(n * degree^3).
class NeighborBitsets {
 public:
  explicit NeighborBitsets(const InteractionGraph& g)
      : words_((g.numNodes() + 63) / 64), bits_(g.numNodes() * words_, 0), degree_(g.numNodes(), 0) {
    for (VarId v = 0; v < g.numNodes(); ++v) {
      for (VarId u : g.neighbors(v)) row(v)[u / 64] |= std::uint64_t{1} << (u % 64);
      degree_[v] = g.neighbors(v).size();
    }
  }

  std::size_t degree(VarId v) const { return degree_[v]; }
  template <class F>
  void forEachNeighbor(VarId v, F&& f) const {
    const std::uint64_t* r = row(v);
    for (std::size_t w = 0; w < words_; ++w)
      for (std::uint64_t x = r[w]; x; x &= x - 1) f(static_cast<VarId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(x))));
  }
  double fill(VarId u) const {
    // Pairs of neighbours that are not adjacent: sum over a of |N(u) \ N(a) \ {a}|, halved.
    const std::uint64_t* ru = row(u);
    std::size_t missing = 0;
    forEachNeighbor(u, [&](VarId a) {
      const std::uint64_t* ra = row(a);
      for (std::size_t w = 0; w < words_; ++w) missing += bitCount(ru[w] & ~ra[w]);
      missing -= 1;  // a itself is in N(u) but not in N(a)
    });
    return static_cast<double>(missing) / 2;
  }
  void eliminate(VarId v, std::vector<VarId>& nv) {
    nv.clear();
    forEachNeighbor(v, [&](VarId a) { nv.push_back(a); });
    const std::uint64_t* rv = row(v);
    for (VarId a : nv) {
      std::uint64_t* ra = row(a);
      for (std::size_t w = 0; w < words_; ++w) ra[w] |= rv[w];
      clear(a, a);
      clear(a, v);
    }
    std::fill(row(v), row(v) + words_, 0);
    for (VarId a : nv) {
      std::size_t d = 0;
      for (std::size_t w = 0; w < words_; ++w) d += bitCount(row(a)[w]);
      degree_[a] = d;
    }
  }

 private:
  std::uint64_t* row(VarId v) { return bits_.data() + static_cast<std::size_t>(v) * words_; }
  const std::uint64_t* row(VarId v) const { return bits_.data() + static_cast<std::size_t>(v) * words_; }
  void clear(VarId v, VarId u) { row(v)[u / 64] &= ~(std::uint64_t{1} << (u % 64)); }

  std::size_t words_;
  std::vector<std::uint64_t> bits_;
  std::vector<std::size_t> degree_;
};

// Greedy elimination on either graph form: repeatedly eliminate the node with the
// smallest (score, weight), updating only the nodes whose score can change. Empty when a
// clique's log table size is above giveUpLog.
template <class Graph>
std::vector<VarId> greedyOrder(Graph& graph, const std::vector<std::size_t>& cards, Ordering how, double giveUpLog) {
  const std::size_t n = cards.size();
  std::vector<double> logCard(n);
  for (std::size_t v = 0; v < n; ++v) logCard[v] = std::log(static_cast<double>(cards[v]));
  auto weight = [&](VarId u) {
    double w = logCard[u];
    graph.forEachNeighbor(u, [&](VarId a) { w += logCard[a]; });
    return w;
  };
  using Key = std::tuple<double, double, VarId>;
  auto key = [&](VarId u) -> Key {
    const double w = weight(u);
    switch (how) {
      case Ordering::MinFill: return {graph.fill(u), w, u};
      case Ordering::MinDegree: return {static_cast<double>(graph.degree(u)), w, u};
      default: return {w, 0.0, u};
    }
  };
  std::set<Key> queue;
  std::vector<Key> current(n);
  for (VarId v = 0; v < n; ++v) {
    current[v] = key(v);
    queue.insert(current[v]);
  }
  std::vector<char> done(n, 0), mark(n, 0);
  std::vector<VarId> order, nv, touched;
  order.reserve(n);
  auto touch = [&](VarId u) {
    if (!mark[u]) { mark[u] = 1; touched.push_back(u); }
  };
  while (!queue.empty()) {
    const VarId v = std::get<2>(*queue.begin());
    queue.erase(queue.begin());
    done[v] = 1;
    order.push_back(v);
    if (weight(v) > giveUpLog) return {};  // this clique alone is over the caller's limit
    graph.eliminate(v, nv);
    // Scores that may change: the neighbours, and for min-fill their neighbours too.
    touched.clear();
    for (VarId a : nv) {
      touch(a);
      if (how == Ordering::MinFill) graph.forEachNeighbor(a, touch);
    }
    for (VarId u : touched) {
      mark[u] = 0;
      if (done[u]) continue;
      queue.erase(current[u]);
      current[u] = key(u);
      queue.insert(current[u]);
    }
  }
  return order;
}

// An empty result means a greedy heuristic gave up (a clique above giveUpLog, in nats).
std::vector<VarId> orderBy(const InteractionGraph& g, const std::vector<std::size_t>& cards, Ordering how,
                           const EliminationOrderParams& p, double giveUpLog = std::numeric_limits<double>::infinity()) {
  switch (how) {
    case Ordering::Amd: return amdOrder(g);
    case Ordering::Camd: return camdOrder(g, cards, p.camdGroups);
    case Ordering::MinFill:
    case Ordering::MinDegree:
    case Ordering::MinWeight: {
      if (g.numNodes() > p.greedyMaxVariables)
        throw ModelTooLarge("elimination order: " + toString(how) + " is limited to " +
                            std::to_string(p.greedyMaxVariables) + " variables, the graph has " +
                            std::to_string(g.numNodes()));
      if (g.numNodes() <= p.bitsetMaxVariables) {
        NeighborBitsets graph(g);
        return greedyOrder(graph, cards, how, giveUpLog);
      }
      NeighborLists graph(g);
      return greedyOrder(graph, cards, how, giveUpLog);
    }
    case Ordering::Best: break;
  }
  throw InvalidArgument("elimination order: Best is not a single heuristic");
}

}  // namespace

std::string toString(Ordering o) {
  switch (o) {
    case Ordering::Amd: return "amd";
    case Ordering::Camd: return "camd";
    case Ordering::MinFill: return "min-fill";
    case Ordering::MinDegree: return "min-degree";
    case Ordering::MinWeight: return "min-weight";
    case Ordering::Best: return "best";
  }
  return "unknown";
}

void EliminationCost::print(std::ostream& os) const {
  os << "width " << width << ", largest clique table " << maxCliqueEntries << " entries, total " << totalEntries
     << " entries";
}

bool EliminationCost::equals(const EliminationCost& other) const {
  auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
  return width == other.width && close(maxCliqueEntries, other.maxCliqueEntries) &&
         close(totalEntries, other.totalEntries);
}

EliminationOrder::EliminationOrder(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                                   std::vector<VarId> order, Ordering method)
    : order_(std::move(order)), method_(method), cost_(estimate(g, cards, order_)) {}

EliminationOrder EliminationOrder::compute(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                                           const Params& p) {
  LOCI_REQUIRE(cards.size() == g.numNodes(), "elimination order: one cardinality per variable needed");
  if (p.method != Ordering::Best) return EliminationOrder(g, cards, orderBy(g, cards, p.method, p), p.method);
  std::vector<Ordering> candidates{Ordering::Amd, Ordering::Camd};
  if (g.numNodes() <= p.greedyMaxVariables)
    candidates.insert(candidates.end(), {Ordering::MinFill, Ordering::MinWeight, Ordering::MinDegree});
  // Usable candidates (largest clique within giveUpAboveEntries) beat unusable ones;
  // then the smaller total wins. AMD and CAMD always finish; a greedy run stops once a
  // clique is unusable or alone exceeds the best usable total (it cannot win).
  EliminationOrder best;
  bool have = false, haveUsable = false;
  auto usable = [&](const EliminationOrder& o) { return o.cost_.maxCliqueEntries <= p.giveUpAboveEntries; };
  for (Ordering o : candidates) {
    double giveUp = p.giveUpAboveEntries;
    if (haveUsable) giveUp = std::min(giveUp, best.cost_.totalEntries);
    std::vector<VarId> order = orderBy(g, cards, o, p, std::log(giveUp) + 1e-9);
    if (order.empty() && g.numNodes() > 0) continue;
    EliminationOrder c(g, cards, std::move(order), o);
    const bool better = !have || (usable(c) && !haveUsable) ||
                        (usable(c) == haveUsable && c.cost_.totalEntries < best.cost_.totalEntries);
    if (better) {
      best = std::move(c);
      have = true;
      haveUsable = usable(best);
    }
  }
  // Nothing fits: finish the greedy runs that gave up (cheap on bitsets), so a refusal
  // reports the smallest estimate found.
  if (!haveUsable && g.numNodes() <= std::min(p.bitsetMaxVariables, p.greedyMaxVariables))
    for (Ordering o : {Ordering::MinFill, Ordering::MinWeight, Ordering::MinDegree}) {
      EliminationOrder c(g, cards, orderBy(g, cards, o, p), o);
      if (c.cost_.maxCliqueEntries < best.cost_.maxCliqueEntries) best = std::move(c);
    }
  return best;
}

EliminationCost EliminationOrder::estimate(const InteractionGraph& g, const std::vector<std::size_t>& cards,
                                           const std::vector<VarId>& order) {
  LOCI_REQUIRE(cards.size() == g.numNodes(), "elimination order: one cardinality per variable needed");
  EliminationCost c;
  eliminateSymbolically(
      g, order, false,
      [&](std::size_t k, const std::vector<std::uint32_t>& later) {
        double entries = static_cast<double>(cards[order[k]]);
        for (std::uint32_t p : later) entries *= static_cast<double>(cards[order[p]]);
        c.width = std::max(c.width, later.size());
        c.maxCliqueEntries = std::max(c.maxCliqueEntries, entries);
        c.totalEntries += entries;
      },
      nullptr);
  return c;
}

std::vector<std::vector<std::uint32_t>> EliminationOrder::laterNeighbors(const InteractionGraph& g,
                                                                         const std::vector<VarId>& order) {
  std::vector<std::vector<std::uint32_t>> sets;
  eliminateSymbolically(g, order, true, [](std::size_t, const std::vector<std::uint32_t>&) {}, &sets);
  return sets;
}

void EliminationOrder::print(std::ostream& os) const {
  os << "EliminationOrder(" << toString(method_) << "): ";
  cost_.print(os);
  os << "\n  order:";
  for (VarId v : order_) os << " " << v;
  os << "\n";
}

std::ostream& operator<<(std::ostream& os, const EliminationOrder& o) {
  o.print(os);
  return os;
}

}  // namespace loci
