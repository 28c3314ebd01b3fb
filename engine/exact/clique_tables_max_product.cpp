// Max-product on the clique tables: the collect pass in log space with max for sum,
// then the traceback from each root (see junction_tree.h).
#include <algorithm>
#include <limits>

#include "engine/exact/clique_tables.h"

namespace loci::jt {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

}  // namespace

bool CliqueTables::maxProduct(std::vector<std::size_t>& assignment) {
  if (constantsZero_) return false;
  return maxCollect() && traceback(assignment);
}

// Collect in log space: each table is the sum of its pieces' logs and its children's
// messages, and its message to the parent the max over each [own] block.
bool CliqueTables::maxCollect() {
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
    done(c);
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
  return true;
}

// Parents before children: a root's best entry fixes its variables, and each child picks
// its best own states given its already-fixed separator.
bool CliqueTables::traceback(std::vector<std::size_t>& assignment) {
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

}  // namespace loci::jt
