#include "engine/exact/junction_tree.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>

#include "engine/exact/clique_tree.h"
#include "engine/base/error.h"
#include "engine/exact/fused_product.h"
#include "engine/exact/marginal_server.h"
#include "engine/exact/huge_buffer.h"
#include "engine/graph/interaction_graph.h"
#include "engine/exact/table_walk.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Products of pieces spanning at most this many nats stay within the range of doubles
// (exp(-600) ~ 1e-261); wider cliques are initialised in log space.
constexpr double kLinearRange = 600.0;
// Tables are rescaled when their largest entry drops below this.
constexpr double kRescaleBelow = 1e-100;

// A table over some of a clique's variables (in the clique's order), scaled to a largest
// entry of 1, in linear and log form, with the walk that multiplies it into the clique.
struct Piece {
  std::vector<VarId> vars;
  std::vector<std::size_t> cards;
  std::vector<double> linear;
  std::vector<double> log;
  double logMax = 0.0;    // log of the scale removed
  bool allZero = false;
  double logRange = 0.0;  // log(max / smallest nonzero entry)
  TableWalk walk;
};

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

// Groups a clique's factors into few pieces of moderate size, so the clique table is
// touched once per piece instead of once per factor (pairwise models put dozens of
// factors in one clique). Factors are taken by their last variable in the clique order
// so that pieces cover runs of neighbouring dimensions.
// Entries of a product table that is multiplied into a clique of `size` entries.
std::size_t pieceCap(std::size_t size) { return std::clamp<std::size_t>(size / 64, 256, std::size_t{1} << 18); }

std::vector<Piece> makePieces(const FactorGraph& g, const CliqueTree::Node& node) {
  const std::size_t cap = pieceCap(node.size);
  auto posOf = [&](VarId v) {
    return static_cast<std::size_t>(std::find(node.vars.begin(), node.vars.end(), v) - node.vars.begin());
  };
  std::vector<std::pair<std::size_t, std::size_t>> byLast;  // (last position, factor)
  for (std::size_t a : node.factors) {
    std::size_t last = 0;
    for (VarId v : g.factor(a).vars()) last = std::max(last, posOf(v));
    byLast.emplace_back(last, a);
  }
  std::sort(byLast.begin(), byLast.end());
  std::vector<Piece> pieces;
  std::vector<const Factor*> group;
  std::vector<char> in(node.vars.size(), 0);
  std::size_t groupSize = 1;
  auto flush = [&]() {
    if (group.empty()) return;
    pieces.push_back(makePiece(group, node.vars, node.cards));
    group.clear();
    std::fill(in.begin(), in.end(), 0);
    groupSize = 1;
  };
  for (auto [last, a] : byLast) {
    const Factor& f = g.factor(a);
    std::size_t grown = groupSize;
    for (VarId v : f.vars())
      if (!in[posOf(v)]) grown *= node.cards[posOf(v)];
    if (!group.empty() && grown > std::max(cap, f.size())) {
      flush();
      grown = f.size();
    }
    group.push_back(&f);
    for (VarId v : f.vars()) in[posOf(v)] = 1;
    groupSize = grown;
  }
  flush();
  return pieces;
}

// Children whose messages are multiplied together (in a table over the union of their
// separators) before entering their parent's clique: a hub clique with hundreds of
// small children is then touched once per group, not once per child.
struct Inbox {
  std::vector<std::size_t> children;
  std::vector<VarId> vars;         // union of the separators, in the clique's order
  std::vector<std::size_t> cards;
  std::size_t size = 1;
  TableWalk intoClique;            // clique entry -> group table entry
  std::vector<TableWalk> fromChild;  // group table entry -> child's separator entry
};

std::vector<VarId> separatorVars(const CliqueTree::Node& n) {
  return {n.vars.begin() + static_cast<std::ptrdiff_t>(n.numOwn), n.vars.end()};
}
std::vector<std::size_t> separatorCards(const CliqueTree::Node& n) {
  return {n.cards.begin() + static_cast<std::ptrdiff_t>(n.numOwn), n.cards.end()};
}

std::vector<Inbox> makeInboxes(const std::vector<CliqueTree::Node>& nodes, std::size_t p,
                               const std::vector<std::size_t>& children) {
  const auto& node = nodes[p];
  const std::size_t cap = pieceCap(node.size);
  auto posOf = [&](VarId v) {
    return static_cast<std::size_t>(std::find(node.vars.begin(), node.vars.end(), v) - node.vars.begin());
  };
  std::vector<std::pair<std::size_t, std::size_t>> byLast;
  for (std::size_t c : children) {
    std::size_t last = 0;
    for (VarId v : separatorVars(nodes[c])) last = std::max(last, posOf(v));
    byLast.emplace_back(last, c);
  }
  std::sort(byLast.begin(), byLast.end());
  std::vector<Inbox> out;
  std::vector<char> in(node.vars.size(), 0);
  Inbox cur;
  auto flush = [&]() {
    if (cur.children.empty()) return;
    for (std::size_t i = 0; i < node.vars.size(); ++i)
      if (in[i]) {
        cur.vars.push_back(node.vars[i]);
        cur.cards.push_back(node.cards[i]);
      }
    if (cur.children.size() > 1) {
      cur.intoClique = TableWalk(node.cards, stridesIn(node.vars, cur.vars, cur.cards));
      for (std::size_t c : cur.children)
        cur.fromChild.emplace_back(cur.cards, stridesIn(cur.vars, separatorVars(nodes[c]), separatorCards(nodes[c])));
    }
    out.push_back(std::move(cur));
    cur = Inbox{};
    std::fill(in.begin(), in.end(), 0);
  };
  for (auto [last, c] : byLast) {
    std::size_t grown = cur.size;
    for (VarId v : separatorVars(nodes[c]))
      if (!in[posOf(v)]) grown *= node.cards[posOf(v)];
    if (!cur.children.empty() && grown > std::max(cap, nodes[c].separatorSize())) {
      flush();
      grown = nodes[c].separatorSize();
    }
    cur.children.push_back(c);
    for (VarId v : separatorVars(nodes[c])) in[posOf(v)] = 1;
    cur.size = grown;
  }
  flush();
  return out;
}

class Engine {
 public:
  Engine(const FactorGraph& g, const CliqueTree& tree) : g_(g), nodes_(tree.nodes()) {
    offset_.resize(nodes_.size() + 1, 0);
    for (std::size_t c = 0; c < nodes_.size(); ++c) offset_[c + 1] = offset_[c] + nodes_[c].size;
    pool_ = HugeBuffer(offset_.back());  // every entry is written before it is read
    sepOffset_.resize(nodes_.size() + 1, 0);
    for (std::size_t c = 0; c < nodes_.size(); ++c)
      sepOffset_[c + 1] = sepOffset_[c] + (nodes_[c].parent == CliqueTree::kNone ? 0 : nodes_[c].separatorSize());
    seps_ = HugeBuffer(sepOffset_.back());
    up_.resize(nodes_.size());
    pieces_.resize(nodes_.size());
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      pieces_[c] = makePieces(g, node);
      if (node.parent == CliqueTree::kNone) continue;
      const auto& par = nodes_[node.parent];
      const std::vector<VarId> sepVars(node.vars.begin() + static_cast<std::ptrdiff_t>(node.numOwn), node.vars.end());
      const std::vector<std::size_t> sepCards(node.cards.begin() + static_cast<std::ptrdiff_t>(node.numOwn),
                                              node.cards.end());
      up_[c] = TableWalk(par.cards, stridesIn(par.vars, sepVars, sepCards));
    }
    std::vector<std::vector<std::size_t>> children(nodes_.size());
    for (std::size_t c = 0; c < nodes_.size(); ++c)
      if (nodes_[c].parent != CliqueTree::kNone) children[nodes_[c].parent].push_back(c);
    inbox_.resize(nodes_.size());
    fused_.resize(nodes_.size());
    children_ = children;
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      std::vector<std::vector<std::size_t>> strides;
      for (const Piece& p : pieces_[c]) strides.push_back(stridesIn(nodes_[c].vars, p.vars, p.cards));
      for (std::size_t ch : children[c])
        strides.push_back(stridesIn(nodes_[c].vars, separatorVars(nodes_[ch]), separatorCards(nodes_[ch])));
      // Up to a dozen tables; hubs with many children use the grouped messages instead.
      if (strides.size() >= 2 && strides.size() <= 12) fused_[c] = FusedProduct(nodes_[c].cards, strides);
    }
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      inbox_[c] = makeInboxes(nodes_, c, children[c]);
      for (const Inbox& box : inbox_[c]) maxInbox_ = std::max(maxInbox_, box.children.size() > 1 ? box.size : 0);
    }
    for (std::size_t a : tree.constantFactors()) {
      const double v = g.factor(a).toLog()[0];
      constantsZero_ = constantsZero_ || v == kNegInf;
      constantsLog_ += v == kNegInf ? 0.0 : v;
    }
  }

  double* table(std::size_t c) { return pool_.data() + offset_[c]; }
  double* separator(std::size_t c) { return seps_.data() + sepOffset_[c]; }

  // Sum-product. Returns false when Z = 0.
  bool sumProduct(double& logZ) {
    logZ = constantsLog_;
    if (constantsZero_) return false;
    scale_.assign(nodes_.size(), 0.0);
    sepMax_.assign(nodes_.size(), 1.0);
    sepRange_.assign(nodes_.size(), 0.0);
    std::vector<double> rootTotal(nodes_.size(), 0.0);
    std::vector<double> box(maxInbox_);
    // Collect: children come first, so a node's messages are ready at its turn. Large
    // cliques whose tables cannot underflow take their factors and messages in one
    // fused pass; the others one piece and one group of messages at a time.
    const std::vector<Inbox> noInbox;
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      double* b = table(c);
      bool fused = !fused_[c].empty();
      if (fused) {
        double range = 0.0;
        for (const Piece& p : pieces_[c]) {
          if (p.allZero) return false;
          range += p.logRange;
        }
        for (std::size_t ch : children_[c]) range += sepRange_[ch];
        fused = range <= kLinearRange;  // no product of the tables can underflow
      }
      if (fused) {
        std::vector<const double*> src;
        for (const Piece& p : pieces_[c]) {
          src.push_back(p.linear.data());
          scale_[c] += p.logMax;
        }
        for (std::size_t ch : children_[c]) {
          src.push_back(separator(ch));
          scale_[c] += scale_[ch] + std::log(sepMax_[ch]);
        }
        const double mx = fused_[c].run(src, b);
        if (!(mx > 0.0)) return false;
        if (mx < kRescaleBelow) rescale(c, mx);
      } else if (!initSum(c)) {
        return false;
      }
      for (const Inbox& in : fused ? noInbox : inbox_[c]) {
        double pmax = 0.0;
        auto mulTrack = [&pmax](double& x, double s) {
          x *= s;
          pmax = x > pmax ? x : pmax;
        };
        if (in.children.size() == 1) {
          scatter(up_[in.children[0]], b, separator(in.children[0]), mulTrack);
        } else {
          // Multiply the group's messages first, renormalising so they cannot underflow.
          std::fill(box.begin(), box.begin() + static_cast<std::ptrdiff_t>(in.size), 1.0);
          for (std::size_t k = 0; k < in.children.size(); ++k) {
            double bmax = 0.0;
            scatter(in.fromChild[k], box.data(), separator(in.children[k]), [&bmax](double& x, double s) {
              x *= s;
              bmax = x > bmax ? x : bmax;
            });
            if (!(bmax > 0.0)) return false;
            if (bmax < kRescaleBelow) {
              for (std::size_t i = 0; i < in.size; ++i) box[i] /= bmax;
              scale_[c] += std::log(bmax);
            }
          }
          scatter(in.intoClique, b, box.data(), mulTrack);
        }
        for (std::size_t ch : in.children) scale_[c] += scale_[ch] + std::log(sepMax_[ch]);
        if (pmax < kRescaleBelow) {
          if (!(pmax > 0.0)) return false;
          rescale(c, pmax);
        }
      }
      if (node.parent == CliqueTree::kNone) {
        double t = 0.0;
        for (std::size_t i = 0; i < node.size; ++i) t += b[i];
        if (!(t > 0.0)) return false;
        rootTotal[c] = t;
        logZ += scale_[c] + std::log(t);
        continue;
      }
      const std::size_t len = node.ownSize, ns = node.separatorSize();
      double* msg = separator(c);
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
      double mn = 1.0;
      for (std::size_t j = 0; j < ns; ++j) {
        msg[j] *= inv;
        if (msg[j] > 0.0) mn = std::min(mn, msg[j]);
      }
      sepMax_[c] = mx;
      sepRange_[c] = -std::log(mn);
    }
    // Distribute: parents before children; a group's children share one pass over the
    // parent (its marginal onto the group's variables) and each child then sums that.
    std::size_t maxSep = 0;
    for (std::size_t c = 0; c < nodes_.size(); ++c) maxSep = std::max(maxSep, sepOffset_[c + 1] - sepOffset_[c]);
    HugeBuffer freshBuf(maxSep);
    double* fresh = freshBuf.data();
    auto plus = [](double acc, double x) { return acc + x; };
    for (std::size_t p = nodes_.size(); p-- > 0;) {
      double* b = table(p);
      if (nodes_[p].parent == CliqueTree::kNone) {
        const double inv = 1.0 / rootTotal[p];
        for (std::size_t i = 0; i < nodes_[p].size; ++i) b[i] *= inv;
      }
      for (const Inbox& in : inbox_[p]) {
        if (in.children.size() == 1) {
          const std::size_t c = in.children[0];
          std::fill(fresh, fresh + nodes_[c].separatorSize(), 0.0);
          gather(up_[c], b, fresh, plus);
          update(c, fresh);
          continue;
        }
        std::fill(box.begin(), box.begin() + static_cast<std::ptrdiff_t>(in.size), 0.0);
        gather(in.intoClique, b, box.data(), plus);
        for (std::size_t k = 0; k < in.children.size(); ++k) {
          const std::size_t c = in.children[k];
          std::fill(fresh, fresh + nodes_[c].separatorSize(), 0.0);
          gather(in.fromChild[k], box.data(), fresh, plus);
          update(c, fresh);
        }
      }
    }
    return true;
  }

  // Hugin update of child c from the parent's marginal on their separator (`fresh`).
  void update(std::size_t c, const double* fresh) {
    const auto& node = nodes_[c];
    const std::size_t len = node.ownSize, ns = node.separatorSize();
    double* b = table(c);
    double total = 0.0;
    for (std::size_t j = 0; j < ns; ++j) total += fresh[j];
    // The child's table sums to sepMax * old[j] over block j; after the update it is the
    // clique marginal, normalised to 1 without another pass.
    const double* old = separator(c);
    for (std::size_t j = 0; j < ns; ++j) {
      const double r = old[j] > 0.0 ? fresh[j] / (old[j] * sepMax_[c] * total) : 0.0;
      double* blk = b + j * len;
      for (std::size_t k = 0; k < len; ++k) blk[k] *= r;
    }
  }

  // Max-product collect and traceback. Returns false when every assignment is impossible.
  bool maxProduct(std::vector<std::size_t>& assignment) {
    if (constantsZero_) return false;
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      double* b = table(c);
      std::fill(b, b + node.size, 0.0);
      for (const Piece& p : pieces_[c]) {
        if (p.allZero) return false;
        scatter(p.walk, b, p.log.data(), [](double& x, double s) { x += s; });
      }
    }
    std::vector<double> box(maxInbox_);
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      const auto& node = nodes_[c];
      double* b = table(c);
      auto add = [](double& x, double s) { x += s; };
      for (const Inbox& in : inbox_[c]) {
        if (in.children.size() == 1) {
          scatter(up_[in.children[0]], b, separator(in.children[0]), add);
          continue;
        }
        std::fill(box.begin(), box.begin() + static_cast<std::ptrdiff_t>(in.size), 0.0);
        for (std::size_t k = 0; k < in.children.size(); ++k)
          scatter(in.fromChild[k], box.data(), separator(in.children[k]), add);
        scatter(in.intoClique, b, box.data(), add);
      }
      if (node.parent == CliqueTree::kNone) continue;
      const std::size_t len = node.ownSize, ns = node.separatorSize();
      double* msg = separator(c);  // max-product messages reuse the separator storage
      for (std::size_t j = 0; j < ns; ++j) {
        const double* blk = b + j * len;
        double m = kNegInf;
        for (std::size_t k = 0; k < len; ++k) m = blk[k] > m ? blk[k] : m;
        msg[j] = m;
      }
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

  // Marginals over each target's scope from clique c (after sumProduct).
  // Marginals over each target's scope, clique by clique in table order: the tables of
  // the cliques already served become scratch space. Destroys the tables.
  void marginals(std::vector<std::vector<MarginalTarget*>>& perNode) {
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      MarginalServer(pool_.data(), offset_[c]).serve(table(c), nodes_[c].vars, nodes_[c].cards, std::move(perNode[c]));
    }
  }

 private:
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
    for (const Piece& p : pieces_[c]) {
      if (p.allZero) return false;
      range += p.logRange;
      scale_[c] += p.logMax;
    }
    if (range <= kLinearRange) {
      // Every nonzero product lies in [exp(-range), 1]: linear space is exact enough.
      std::fill(b, b + node.size, 1.0);
      for (const Piece& p : pieces_[c]) scatter(p.walk, b, p.linear.data(), [](double& x, double s) { x *= s; });
      if (pieces_[c].size() > 1) {
        double mx = 0.0;
        for (std::size_t i = 0; i < node.size; ++i) mx = std::max(mx, b[i]);
        if (!(mx > 0.0)) return false;
        if (mx < kRescaleBelow) rescale(c, mx);
      }
      return true;
    }
    // Wide dynamic range: sum logs, then exponentiate relative to the largest entry.
    std::fill(b, b + node.size, 0.0);
    for (const Piece& p : pieces_[c]) scatter(p.walk, b, p.log.data(), [](double& x, double s) { x += s; });
    double mx = kNegInf;
    for (std::size_t i = 0; i < node.size; ++i) mx = std::max(mx, b[i]);
    if (mx == kNegInf) return false;
    for (std::size_t i = 0; i < node.size; ++i) b[i] = b[i] == kNegInf ? 0.0 : std::exp(b[i] - mx);
    scale_[c] += mx;
    return true;
  }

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
  std::vector<FusedProduct> fused_;            // pieces and children in one pass (large cliques)
  std::vector<double> sepRange_;            // log(max / smallest nonzero) of each message
  std::size_t maxInbox_ = 0;
  double constantsLog_ = 0.0;               // empty-scope factors
  bool constantsZero_ = false;
  std::vector<double> scale_;                // log of each table's removed scale
  std::vector<double> sepMax_;               // their removed scale
};

std::string sci(double x) {
  std::ostringstream os;
  os << std::setprecision(3) << x;
  return os.str();
}

[[noreturn]] void inconsistent(const FactorGraph& g, const Evidence& e) {
  throw InconsistentEvidence("junction tree: " + zeroProbabilityReason(g, e));
}

}  // namespace

EliminationOrder JunctionTree::plan(const FactorGraph& g, const Evidence& e) const {
  const FactorGraph gc = e.empty() ? FactorGraph() : condition(g, e);
  const FactorGraph& model = e.empty() ? g : gc;
  EliminationOrderParams op = params_.ordering;
  op.giveUpAboveEntries = std::min(op.giveUpAboveEntries, params_.maxCliqueEntries);
  return EliminationOrder::compute(InteractionGraph(model), model.cards(), op);
}

InferenceResult JunctionTree::run(const FactorGraph& g, const Evidence& e) const {
  const Stopwatch clock;
  std::optional<FactorGraph> conditioned;
  if (!e.empty()) conditioned = condition(g, e);
  const FactorGraph& gc = conditioned ? *conditioned : g;

  EliminationOrderParams op = params_.ordering;
  op.giveUpAboveEntries = std::min(op.giveUpAboveEntries, params_.maxCliqueEntries);
  const EliminationOrder order = EliminationOrder::compute(InteractionGraph(gc), gc.cards(), op);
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
    // Every marginal comes from the smallest clique holding its scope; each clique
    // serves all of its targets together.
    std::vector<std::vector<std::size_t>> nodesOf(gc.numVariables());
    for (std::size_t c = 0; c < tree.nodes().size(); ++c)
      for (VarId v : tree.nodes()[c].vars) nodesOf[v].push_back(c);
    auto smallestHolding = [&](const std::vector<VarId>& scope) {
      std::size_t best = CliqueTree::kNone;
      for (std::size_t c : nodesOf[scope.front()]) {
        const auto& nv = tree.nodes()[c].vars;
        const bool all = std::all_of(scope.begin(), scope.end(),
                                     [&](VarId v) { return std::find(nv.begin(), nv.end(), v) != nv.end(); });
        if (all && (best == CliqueTree::kNone || tree.nodes()[c].size < tree.nodes()[best].size)) best = c;
      }
      return best;
    };
    const std::size_t nf = params_.factorMarginals ? g.numFactors() : 0;
    std::vector<Factor> varMarg(gc.numVariables()), facMarg(nf, Factor::scalar(1.0));
    std::vector<MarginalTarget> targets;
    targets.reserve(gc.numVariables() + nf);
    std::vector<std::vector<MarginalTarget*>> perNode(tree.nodes().size());
    for (VarId v = 0; v < gc.numVariables(); ++v) targets.push_back({{v}, &varMarg[v]});
    for (std::size_t a = 0; a < nf; ++a)
      if (gc.factor(a).arity() > 0) targets.push_back({gc.factor(a).vars(), &facMarg[a]});  // condition() keeps indices
    for (MarginalTarget& t : targets) perNode[smallestHolding(t.scope)].push_back(&t);
    engine.marginals(perNode);  // max-product below rebuilds the tables it needs
    r.marginals.resize(gc.numVariables());
    for (VarId v = 0; v < gc.numVariables(); ++v) r.marginals[v] = varMarg[v].values();
    for (std::size_t a = 0; a < nf; ++a) {
      Factor m = std::move(facMarg[a]);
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
  if (params_.map) {
    MapResult map;
    if (!engine.maxProduct(map.assignment)) inconsistent(g, e);
    map.logScore = gc.logScore(map.assignment);
    map.feasible = map.logScore != kNegInf;
    map.exact = true;
    if (r.logZ) map.logProbability = map.logScore - *r.logZ;
    r.map = std::move(map);
  }
  r.seconds = clock.seconds();
  return r;
}

}  // namespace loci
