#include "engine/junction_tree.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/clique_tree.h"
#include "engine/error.h"
#include "engine/interaction_graph.h"
#include "engine/table_walk.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// A clique whose factors together span more than this many nats may underflow when
// multiplied in linear space, so it is initialised in log space instead.
constexpr double kLinearRange = 600.0;
// Tables are rescaled when their largest entry drops below this.
constexpr double kRescaleBelow = 1e-100;

// Stride, in a small table over smallVars (first fastest), of each of bigVars (0 if absent).
std::vector<std::size_t> stridesIn(const std::vector<VarId>& bigVars, const std::vector<VarId>& smallVars,
                                   const std::vector<std::size_t>& smallCards) {
  std::vector<std::size_t> out(bigVars.size(), 0);
  std::size_t s = 1;
  for (std::size_t i = 0; i < smallVars.size(); ++i) {
    const auto it = std::find(bigVars.begin(), bigVars.end(), smallVars[i]);
    LOCI_REQUIRE(it != bigVars.end(), "junction tree: a table's variable is missing from its clique");
    out[static_cast<std::size_t>(it - bigVars.begin())] = s;
    s *= smallCards[i];
  }
  return out;
}

// big[i] op= small[index(i)] for every entry of the big table.
template <class Op>
void scatter(const TableWalk& w, double* big, const double* small, Op op) {
  const std::size_t len = w.block(), st = w.step();
  if (st == 0) {
    w.forEach([&](std::size_t i, std::size_t j) {
      const double s = small[j];
      double* b = big + i;
      for (std::size_t k = 0; k < len; ++k) op(b[k], s);
    });
  } else if (st == 1) {
    w.forEach([&](std::size_t i, std::size_t j) {
      double* b = big + i;
      const double* s = small + j;
      for (std::size_t k = 0; k < len; ++k) op(b[k], s[k]);
    });
  } else {
    w.forEach([&](std::size_t i, std::size_t j) {
      for (std::size_t k = 0; k < len; ++k) op(big[i + k], small[j + k * st]);
    });
  }
}

// small[index(i)] = combine(small[index(i)], big[i]) for every entry of the big table.
template <class Combine>
void gather(const TableWalk& w, const double* big, double* small, Combine combine) {
  const std::size_t len = w.block(), st = w.step();
  if (st == 0) {
    w.forEach([&](std::size_t i, std::size_t j) {
      double acc = small[j];
      const double* b = big + i;
      for (std::size_t k = 0; k < len; ++k) acc = combine(acc, b[k]);
      small[j] = acc;
    });
  } else {
    w.forEach([&](std::size_t i, std::size_t j) {
      for (std::size_t k = 0; k < len; ++k) small[j + k * st] = combine(small[j + k * st], big[i + k]);
    });
  }
}

// A factor's table scaled to a largest entry of 1, in linear and log form.
struct Prepared {
  std::vector<double> linear;
  std::vector<double> log;
  double logMax = 0.0;  // log of the scale removed
  double logRange = 0.0;  // log(max / smallest nonzero entry)
  bool allZero = false;
};

Prepared prepare(const Factor& f) {
  Prepared p;
  const Factor lg = f.toLog();
  const double mx = lg.maxValue();
  if (mx == kNegInf) {
    p.allZero = true;
    return p;
  }
  p.logMax = mx;
  p.log.resize(f.size());
  p.linear.resize(f.size());
  double mn = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v = lg[i] == kNegInf ? kNegInf : lg[i] - mx;
    p.log[i] = v;
    p.linear[i] = v == kNegInf ? 0.0 : std::exp(v);
    if (v != kNegInf) mn = std::min(mn, v);
  }
  p.logRange = -mn;
  return p;
}

class Engine {
 public:
  Engine(const FactorGraph& g, const CliqueTree& tree) : g_(g), tree_(tree), nodes_(tree.nodes()) {
    offset_.resize(nodes_.size() + 1, 0);
    for (std::size_t c = 0; c < nodes_.size(); ++c) offset_[c + 1] = offset_[c] + nodes_[c].size;
    pool_.assign(offset_.back(), 0.0);
    up_.resize(nodes_.size());
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      if (node.parent == CliqueTree::kNone) continue;
      const auto& par = nodes_[node.parent];
      const std::vector<VarId> sepVars(node.vars.begin() + static_cast<std::ptrdiff_t>(node.numOwn), node.vars.end());
      const std::vector<std::size_t> sepCards(node.cards.begin() + static_cast<std::ptrdiff_t>(node.numOwn),
                                              node.cards.end());
      up_[c] = TableWalk(par.cards, stridesIn(par.vars, sepVars, sepCards));
    }
    prepared_.reserve(g.numFactors());
    for (const Factor& f : g.factors()) prepared_.push_back(prepare(f));
  }

  double* table(std::size_t c) { return pool_.data() + offset_[c]; }

  // Sum-product. Returns false when Z = 0.
  bool sumProduct(double& logZ) {
    logZ = 0.0;
    for (std::size_t a : tree_.constantFactors()) {
      if (prepared_[a].allZero) return false;
      logZ += prepared_[a].logMax;
    }
    scale_.assign(nodes_.size(), 0.0);
    sepOld_.assign(nodes_.size(), {});
    sepMax_.assign(nodes_.size(), 1.0);
    std::vector<double> rootTotal(nodes_.size(), 0.0);
    for (std::size_t c = 0; c < nodes_.size(); ++c)
      if (!initSum(c)) return false;
    // Collect.
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      double* b = table(c);
      if (node.parent == CliqueTree::kNone) {
        double t = 0.0;
        for (std::size_t i = 0; i < node.size; ++i) t += b[i];
        if (!(t > 0.0)) return false;
        rootTotal[c] = t;
        logZ += scale_[c] + std::log(t);
        continue;
      }
      const std::size_t len = node.ownSize, ns = node.separatorSize();
      auto& msg = sepOld_[c];
      msg.assign(ns, 0.0);
      double mx = 0.0;
      for (std::size_t j = 0; j < ns; ++j) {
        const double* blk = b + j * len;
        double s = 0.0;
        for (std::size_t k = 0; k < len; ++k) s += blk[k];
        msg[j] = s;
        mx = std::max(mx, s);
      }
      if (!(mx > 0.0)) return false;
      const double inv = 1.0 / mx;
      for (double& m : msg) m *= inv;
      sepMax_[c] = mx;
      const std::size_t p = node.parent;
      double pmax = 0.0;
      scatter(up_[c], table(p), msg.data(), [&pmax](double& x, double s) {
        x *= s;
        pmax = x > pmax ? x : pmax;
      });
      scale_[p] += scale_[c] + std::log(mx);
      if (pmax < kRescaleBelow) {
        if (!(pmax > 0.0)) return false;
        rescale(p, pmax);
      }
    }
    // Distribute.
    std::vector<double> fresh;
    for (std::size_t c = nodes_.size(); c-- > 0;) {
      const auto& node = nodes_[c];
      double* b = table(c);
      if (node.parent == CliqueTree::kNone) {
        const double inv = 1.0 / rootTotal[c];
        for (std::size_t i = 0; i < node.size; ++i) b[i] *= inv;
        continue;
      }
      const std::size_t len = node.ownSize, ns = node.separatorSize();
      fresh.assign(ns, 0.0);
      gather(up_[c], table(node.parent), fresh.data(), [](double acc, double x) { return acc + x; });
      double total = 0.0;
      for (double x : fresh) total += x;
      // The child's table sums to sepMax * sum(old) over each block; after the update it
      // is the clique marginal, normalised to 1 without another pass.
      const auto& old = sepOld_[c];
      for (std::size_t j = 0; j < ns; ++j) {
        const double r = old[j] > 0.0 ? fresh[j] / (old[j] * sepMax_[c] * total) : 0.0;
        double* blk = b + j * len;
        for (std::size_t k = 0; k < len; ++k) blk[k] *= r;
      }
    }
    return true;
  }

  // Max-product collect and traceback. Returns false when every assignment is impossible.
  bool maxProduct(std::vector<std::size_t>& assignment) {
    for (std::size_t a : tree_.constantFactors())
      if (prepared_[a].allZero) return false;
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      double* b = table(c);
      std::fill(b, b + node.size, 0.0);
      for (std::size_t a : node.factors) {
        if (prepared_[a].allZero) return false;
        const Factor& f = g_.factor(a);
        scatter(TableWalk(node.cards, stridesIn(node.vars, f.vars(), f.cards())), b, prepared_[a].log.data(),
                [](double& x, double s) { x += s; });
      }
    }
    std::vector<double> msg;
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      if (node.parent == CliqueTree::kNone) continue;
      const double* b = table(c);
      const std::size_t len = node.ownSize, ns = node.separatorSize();
      msg.assign(ns, kNegInf);
      for (std::size_t j = 0; j < ns; ++j) {
        const double* blk = b + j * len;
        double m = kNegInf;
        for (std::size_t k = 0; k < len; ++k) m = blk[k] > m ? blk[k] : m;
        msg[j] = m;
      }
      scatter(up_[c], table(node.parent), msg.data(), [](double& x, double s) { x += s; });
    }
    assignment.assign(g_.numVariables(), 0);
    for (std::size_t c = nodes_.size(); c-- > 0;) {
      const auto& node = nodes_[c];
      const double* b = table(c);
      std::size_t base = 0, len = node.size;
      if (node.parent != CliqueTree::kNone) {
        std::size_t s = 1;
        for (std::size_t i = node.numOwn; i < node.vars.size(); ++i) {
          base += assignment[node.vars[i]] * s;
          s *= node.cards[i];
        }
        base *= node.ownSize;
        len = node.ownSize;
      }
      std::size_t best = 0;
      double bv = kNegInf;
      for (std::size_t k = 0; k < len; ++k)
        if (b[base + k] > bv) {
          bv = b[base + k];
          best = k;
        }
      if (bv == kNegInf) return false;
      const std::size_t nDecode = node.parent == CliqueTree::kNone ? node.vars.size() : node.numOwn;
      for (std::size_t i = 0; i < nDecode; ++i) {
        assignment[node.vars[i]] = best % node.cards[i];
        best /= node.cards[i];
      }
    }
    return true;
  }

  // Marginal of v from the smallest clique holding it (after sumProduct).
  std::vector<double> variableMarginal(VarId v, std::size_t c) {
    const auto& node = nodes_[c];
    std::size_t q = 0, stride = 1;
    while (node.vars[q] != v) stride *= node.cards[q++];
    const std::size_t card = node.cards[q], outer = node.size / (stride * card);
    std::vector<double> m(card, 0.0);
    const double* b = table(c);
    for (std::size_t o = 0; o < outer; ++o)
      for (std::size_t s = 0; s < card; ++s) {
        const double* blk = b + (o * card + s) * stride;
        double acc = 0.0;
        for (std::size_t i = 0; i < stride; ++i) acc += blk[i];
        m[s] += acc;
      }
    normalise(m);
    return m;
  }

  // Marginal over f's scope from clique c (after sumProduct).
  Factor factorMarginal(const Factor& f, std::size_t c) {
    const auto& node = nodes_[c];
    Factor out = Factor::constant(f.vars(), f.cards(), 0.0);
    gather(TableWalk(node.cards, stridesIn(node.vars, f.vars(), f.cards())), table(c), out.values().data(),
           [](double acc, double x) { return acc + x; });
    normalise(out.values());
    return out;
  }

 private:
  static void normalise(std::vector<double>& v) {
    double t = 0.0;
    for (double x : v) t += x;
    if (t > 0.0)
      for (double& x : v) x /= t;
  }

  void rescale(std::size_t c, double mx) {
    double* b = table(c);
    const double inv = 1.0 / mx;
    for (std::size_t i = 0; i < nodes_[c].size; ++i) b[i] *= inv;
    scale_[c] += std::log(mx);
  }

  bool initSum(std::size_t c) {
    const auto& node = nodes_[c];
    double* b = table(c);
    double range = 0.0;
    for (std::size_t a : node.factors) {
      if (prepared_[a].allZero) return false;
      range += prepared_[a].logRange;
      scale_[c] += prepared_[a].logMax;
    }
    if (range <= kLinearRange) {
      std::fill(b, b + node.size, 1.0);
      for (std::size_t a : node.factors) {
        const Factor& f = g_.factor(a);
        scatter(TableWalk(node.cards, stridesIn(node.vars, f.vars(), f.cards())), b, prepared_[a].linear.data(),
                [](double& x, double s) { x *= s; });
      }
      double mx = 0.0;
      for (std::size_t i = 0; i < node.size; ++i) mx = std::max(mx, b[i]);
      if (!(mx > 0.0)) return false;
      if (mx < kRescaleBelow) rescale(c, mx);
      return true;
    }
    // Wide dynamic range: sum logs, then exponentiate relative to the largest entry.
    std::fill(b, b + node.size, 0.0);
    for (std::size_t a : node.factors) {
      const Factor& f = g_.factor(a);
      scatter(TableWalk(node.cards, stridesIn(node.vars, f.vars(), f.cards())), b, prepared_[a].log.data(),
              [](double& x, double s) { x += s; });
    }
    double mx = kNegInf;
    for (std::size_t i = 0; i < node.size; ++i) mx = std::max(mx, b[i]);
    if (mx == kNegInf) return false;
    for (std::size_t i = 0; i < node.size; ++i) b[i] = b[i] == kNegInf ? 0.0 : std::exp(b[i] - mx);
    scale_[c] += mx;
    return true;
  }

  const FactorGraph& g_;
  const CliqueTree& tree_;
  const std::vector<CliqueTree::Node>& nodes_;
  std::vector<std::size_t> offset_;
  std::vector<double> pool_;
  std::vector<TableWalk> up_;  // parent table -> this node's separator
  std::vector<Prepared> prepared_;
  std::vector<double> scale_;                 // log of each table's removed scale
  std::vector<std::vector<double>> sepOld_;   // collect messages (normalised)
  std::vector<double> sepMax_;                // their removed scale
};

std::string sci(double x) {
  std::ostringstream os;
  os << std::setprecision(3) << x;
  return os.str();
}

[[noreturn]] void inconsistent(const FactorGraph& g, const Evidence& e) {
  throw InconsistentEvidence("junction tree: the model has probability zero everywhere (Z = 0) given " +
                             e.describe(g));
}

}  // namespace

EliminationOrder JunctionTree::plan(const FactorGraph& g, const Evidence& e) const {
  const FactorGraph gc = e.empty() ? FactorGraph() : condition(g, e);
  const FactorGraph& model = e.empty() ? g : gc;
  return EliminationOrder::compute(InteractionGraph(model), model.cards(), params_.ordering);
}

InferenceResult JunctionTree::run(const FactorGraph& g, const Evidence& e) const {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<FactorGraph> conditioned;
  if (!e.empty()) conditioned = condition(g, e);
  const FactorGraph& gc = conditioned ? *conditioned : g;

  const EliminationOrder order =
      EliminationOrder::compute(InteractionGraph(gc), gc.cards(), params_.ordering);
  const EliminationCost& cost = order.cost();
  if (cost.maxCliqueEntries > params_.maxCliqueEntries)
    throw ModelTooLarge("junction tree: the largest clique table would have " + sci(cost.maxCliqueEntries) +
                        " entries (induced width " + std::to_string(cost.width) + ", " + toString(order.method()) +
                        " order), above the limit of " + sci(params_.maxCliqueEntries) + " entries");
  if (cost.totalEntries > params_.maxTotalEntries)
    throw ModelTooLarge("junction tree: the clique tables would have " + sci(cost.totalEntries) +
                        " entries in total (largest " + sci(cost.maxCliqueEntries) + ", induced width " +
                        std::to_string(cost.width) + "), above the limit of " + sci(params_.maxTotalEntries));

  const CliqueTree tree(gc, order);
  Engine engine(gc, tree);
  InferenceResult r;
  r.method = "jt";
  r.stop = StopReason::Exact;
  if (params_.marginals) {
    double logZ = 0.0;
    if (!engine.sumProduct(logZ)) inconsistent(g, e);
    r.logZ = logZ;
    // Each variable from the smallest clique holding it.
    std::vector<std::size_t> smallest(gc.numVariables(), CliqueTree::kNone);
    std::vector<std::vector<std::size_t>> nodesOf(gc.numVariables());
    for (std::size_t c = 0; c < tree.nodes().size(); ++c)
      for (VarId v : tree.nodes()[c].vars) {
        nodesOf[v].push_back(c);
        if (smallest[v] == CliqueTree::kNone || tree.nodes()[c].size < tree.nodes()[smallest[v]].size) smallest[v] = c;
      }
    r.marginals.resize(gc.numVariables());
    for (VarId v = 0; v < gc.numVariables(); ++v) r.marginals[v] = engine.variableMarginal(v, smallest[v]);
    if (params_.factorMarginals) {
      r.factorMarginals.reserve(g.numFactors());
      for (std::size_t a = 0; a < g.numFactors(); ++a) {
        const Factor& f = gc.factor(a);  // condition() keeps factor indices
        Factor m = Factor::scalar(1.0);
        if (f.arity() > 0) {
          std::size_t best = CliqueTree::kNone;
          for (std::size_t c : nodesOf[f.vars().front()]) {
            const auto& nv = tree.nodes()[c].vars;
            const bool holds = std::all_of(f.vars().begin(), f.vars().end(),
                                           [&](VarId v) { return std::find(nv.begin(), nv.end(), v) != nv.end(); });
            if (holds && (best == CliqueTree::kNone || tree.nodes()[c].size < tree.nodes()[best].size)) best = c;
          }
          m = engine.factorMarginal(f, best);
        }
        // Clamped variables left the conditioned scope: their marginal is the clamp.
        for (VarId v : g.factor(a).vars()) {
          auto it = e.hard().find(v);
          if (it == e.hard().end()) continue;
          const std::size_t card = g.variable(v).card();
          std::vector<double> delta(card, 0.0);
          delta[it->second] = 1.0;
          m *= Factor({v}, {card}, std::move(delta));
        }
        r.factorMarginals.push_back(std::move(m));
      }
    }
  }
  if (params_.map) {
    MapResult map;
    if (!engine.maxProduct(map.assignment)) inconsistent(g, e);
    map.logScore = gc.logScore(map.assignment);
    map.feasible = map.logScore != kNegInf;
    map.exact = true;
    if (r.logZ) map.logProbability = map.logScore - *r.logZ;
    r.map = std::move(map);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace loci
