// Sum-product on the clique tables (Hugin style): collect, children before parents,
// then distribute, parents before children; the equations are in junction_tree.h.
#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>

#include "engine/base/thread_pool.h"
#include "engine/exact/clique_tables.h"

namespace loci::jt {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Products of pieces spanning at most this many nats stay within the range of doubles
// (exp(-600) ~ 1e-261); wider cliques are initialised in log space.
constexpr double kLinearRange = 600.0;
// Tables are rescaled when their largest entry drops below this.
constexpr double kRescaleBelow = 1e-100;

}  // namespace

bool CliqueTables::sumProduct(double& logZ, ThreadPool* pool) {
  logZ = constantsLog_;
  if (constantsZero_) return false;
  scale_.assign(nodes_.size(), 0.0);
  sepMax_.assign(nodes_.size(), 1.0);
  sepRange_.assign(nodes_.size(), 0.0);
  std::vector<double> rootTotal(nodes_.size(), 0.0);
  if (pool && pool->threads() < 2) pool = nullptr;
  std::size_t maxSep = 0;
  for (std::size_t c = 0; c < nodes_.size(); ++c) maxSep = std::max(maxSep, sepOffset_[c + 1] - sepOffset_[c]);
  std::vector<Scratch> scratch(pool ? pool->threads() : 1);
  for (Scratch& s : scratch) {
    s.box.resize(maxInbox_);
    s.fresh = HugeBuffer(maxSep);
  }
  if (!collect(rootTotal, scratch, pool)) return false;
  for (std::size_t c = 0; c < nodes_.size(); ++c)  // roots in order, at any thread count
    if (nodes_[c].parent == CliqueTree::kNone) logZ += scale_[c] + std::log(rootTotal[c]);
  distribute(rootTotal, scratch, pool);
  return true;
}

// Collect: children come first, so a node's messages are ready at its turn.
bool CliqueTables::collect(std::vector<double>& rootTotal, std::vector<Scratch>& scratch, ThreadPool* pool) {
  if (!pool) {
    for (std::size_t c = 0; c < nodes_.size(); ++c) {
      if (!collectNode(c, rootTotal, scratch[0])) return false;
      done(c);
    }
    return true;
  }
  std::vector<std::uint8_t> ok(nodes_.size(), 1);
  bool failed = false;
  forEachLevel(true, *pool, [&](std::size_t c, std::size_t w) {
    ok[c] = collectNode(c, rootTotal, scratch[w]) ? 1 : 0;
  });
  for (std::uint8_t o : ok) failed = failed || !o;
  return !failed;
}

// One clique of the collect pass. Large cliques whose tables cannot underflow take their
// factors and messages in one fused pass; the others one piece and one group of
// messages at a time. A root keeps its total (its component's Z, scaled).
bool CliqueTables::collectNode(std::size_t c, std::vector<double>& rootTotal, Scratch& s) {
  const auto& node = nodes_[c];
  const bool fused = fusable(c);
  if (fused ? !initFused(c) : !initSum(c)) return false;
  if (!fused && !absorbChildren(c, s.box)) return false;
  if (node.parent != CliqueTree::kNone) return sendUp(c);
  const double* b = table(c);
  double t = 0.0;
  for (std::size_t i = 0; i < node.size; ++i) t += b[i];
  if (!(t > 0.0)) return false;
  rootTotal[c] = t;
  return true;
}

// A clique with a fused product whose pieces and messages span few enough nats that no
// product of them can underflow.
bool CliqueTables::fusable(std::size_t c) const {
  if (fused_[c].empty()) return false;
  double range = 0.0;
  for (const Piece& p : pieces_[c]) {
    if (p.allZero) return false;  // initSum reports it
    range += p.logRange;
  }
  for (std::size_t ch : children_[c]) range += sepRange_[ch];
  return range <= kLinearRange;
}

// The clique's pieces and its children's messages, multiplied in one pass.
bool CliqueTables::initFused(std::size_t c) {
  std::vector<const double*> src;
  for (const Piece& p : pieces_[c]) {
    src.push_back(p.linear.data());
    scale_[c] += p.logMax;
  }
  for (std::size_t ch : children_[c]) {
    src.push_back(separator(ch));
    scale_[c] += scale_[ch] + std::log(sepMax_[ch]);
  }
  const double mx = fused_[c].run(src, table(c));
  if (!(mx > 0.0)) return false;
  if (mx < kRescaleBelow) rescale(c, mx);
  return true;
}

// The clique's pieces multiplied into its table, in linear space when that is exact
// enough, in log space otherwise.
bool CliqueTables::initSum(std::size_t c) {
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

// The children's messages multiplied into the clique table, one group at a time.
bool CliqueTables::absorbChildren(std::size_t c, std::vector<double>& box) {
  double* b = table(c);
  for (const Inbox& in : inbox_[c]) {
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
  return true;
}

// The message to the parent: the table summed over each [own] block, normalised to a
// largest entry of 1 (the scale kept in sepMax_, its range in sepRange_).
bool CliqueTables::sendUp(std::size_t c) {
  const auto& node = nodes_[c];
  const double* b = table(c);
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
  return true;
}

// Distribute: parents before children.
void CliqueTables::distribute(const std::vector<double>& rootTotal, std::vector<Scratch>& scratch, ThreadPool* pool) {
  if (!pool) {
    for (std::size_t p = nodes_.size(); p-- > 0;) {
      distributeNode(p, rootTotal, scratch[0]);
      done(p);
    }
    return;
  }
  forEachLevel(false, *pool, [&](std::size_t p, std::size_t w) { distributeNode(p, rootTotal, scratch[w]); });
}

// Clique p to its children: a group's children share one pass over the parent (its
// marginal onto the group's variables) and each child then sums that.
void CliqueTables::distributeNode(std::size_t p, const std::vector<double>& rootTotal, Scratch& s) {
  auto plus = [](double acc, double x) { return acc + x; };
  double* b = table(p);
  double* fresh = s.fresh.data();
  std::vector<double>& box = s.box;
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

// Hugin update of child c from the parent's marginal on their separator (`fresh`).
void CliqueTables::update(std::size_t c, const double* fresh) {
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

void CliqueTables::rescale(std::size_t c, double mx) {
  double* b = table(c);
  const double inv = 1.0 / mx;
  for (std::size_t i = 0; i < nodes_[c].size; ++i) b[i] *= inv;
  scale_[c] += std::log(mx);
}

}  // namespace loci::jt
