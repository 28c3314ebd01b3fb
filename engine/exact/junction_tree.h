// Exact inference on a junction tree (clique tree) built from an elimination order.
//
// Sum-product (Hugin style, on flat arrays): each node's table starts as the product of
// its assigned factors, psi_C = prod_{a in C} f_a. Collect, children before parents:
//   m_{C->P}(s) = sum_{x_C \ s} psi_C(x_C),   psi_P <- psi_P * m_{C->P};
// a root's table then sums to its component's Z. Distribute, parents before children:
//   psi_C <- psi_C * (sum_{x_P \ s} psi_P) / m_{C->P}   (0/0 = 0),
// after which every table is the joint marginal of its clique. Tables and messages are
// rescaled to a largest entry of 1 and the log scale factors accumulated, so log Z does
// not underflow or overflow (a clique whose factors span more than 600 nats, so that
// a linear product could underflow, is initialised in log space instead).
//
// Speed: no generic Factor operation runs in the inner loops. Each clique table is a
// flat [separator][own variables] array (see CliqueTree), so messages to the parent are
// sums over contiguous blocks; products and marginals onto other tables go through
// precomputed TableWalk index maps. A clique's factors are multiplied into a few small
// tables first, and so are the messages of its children, so a clique with dozens of
// factors or hundreds of children is touched once per group. Marginals of variables
// and factors are served per clique with few passes (see MarginalServer).
//
// Max-product: the same collect pass in log space with max for sum,
//   m_{C->P}(s) = max_{x_C \ s} log psi_C(x_C),   log psi_P <- log psi_P + m_{C->P},
// then a traceback from each root: the root's best entry fixes its variables, and each
// child picks its best own states given its already-fixed separator.
//
// Threads (Params::threads): collect runs the cliques of one height (leaves 0), and
// distribute those of one depth (roots 0), in parallel; they root disjoint subtrees.
// Each clique does the same arithmetic in the same order as serially and log Z sums
// the roots in index order, so marginals and log Z are bit-identical at any thread
// count. The gain needs a bushy tree (many independent subtrees); a chain of large
// cliques gains nothing. Max-product and the marginal pass stay serial.
//
// Evidence goes through condition(), so clamped variables stay in their delta unary and
// do not widen cliques. Before any table is built the order's largest clique table and
// total entries are checked against the limits (ModelTooLarge names size and width).
#pragma once

#include <cstddef>
#include <functional>

#include "engine/exact/elimination_order.h"
#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

// How far a run has come, for a progress display: clique-table entries processed, of
// all the passes the run makes (sum-product's collect and distribute, max-product's
// collect; the marginals pass is not counted).
struct JunctionTreeProgress {
  double done = 0.0, total = 0.0;
};

struct JunctionTreeParams {
  EliminationOrderParams ordering;                     // heuristic (Best by default)
  double maxCliqueEntries = double(std::size_t{1} << 27);  // largest table allowed (1 GiB of doubles)
  double maxTotalEntries = double(std::size_t{1} << 28);   // all tables together (2 GiB)
  bool marginals = true;         // sum-product: variable marginals and log Z
  bool factorMarginals = true;   // marginal over each factor's scope (needs marginals)
  bool map = false;              // max-product MAP assignment
  // Sum-product threads (0: one per hardware thread): cliques of disjoint subtrees are
  // processed in parallel, level by level; the result is the same at any thread count.
  std::size_t threads = 1;
  // Called on the calling thread once the tables are planned (done 0, so a caller can
  // judge the size), then after each clique (each level with threads), ending at total.
  std::function<void(const JunctionTreeProgress&)> progress;
};

class JunctionTree {
 public:
  using Params = JunctionTreeParams;

  JunctionTree() = default;
  explicit JunctionTree(Params p) : params_(std::move(p)) {}

  // Throws InconsistentEvidence when Z = 0 (naming the evidence) and ModelTooLarge
  // when the clique tables would exceed the limits.
  InferenceResult run(const FactorGraph& g, const Evidence& e = {}) const;

  // The order run() would use on g given e, with its cost (no tables built).
  EliminationOrder plan(const FactorGraph& g, const Evidence& e = {}) const;
  // Throws ModelTooLarge when the order's tables would exceed the limits.
  void checkLimits(const EliminationOrder& order) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci
