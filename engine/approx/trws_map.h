// MAP by sequential tree-reweighted max-product message passing (TRW-S; Kolmogorov
// 2006, "Convergent tree-reweighted message passing for energy minimization"): a
// labelling, its log score, and an upper bound on the largest log score that, when the
// two meet, certifies the labelling optimal.
//
// The model is put in pairwise form as for TreeReweightedBP (trw_bp.h): the evidence
// applied (condition()), each factor of arity > 2 a hidden variable over its nonzero
// entries (HiddenVariableEncoding), an exact equivalent, so the bound below holds for
// the model. Then theta_i = log of i's unaries, theta_ij = log of the factors on pair
// i < j (PairwiseLogModel); a hard zero is -inf. The variables are taken in VarId order.
//
// Monotone chains: every edge (i, j), i < j, points forward. At node i, with n_in
// edges from earlier nodes and n_out to later ones, the chains through i are
// n_i = max(n_in, n_out, 1): the k-th incoming edge continues into the k-th outgoing
// one, the rest end or start at i. Every edge is on one chain; gamma_i = 1 / n_i.
//
// Update equations (max-sum; m_{i->j} the message along edge ij into j, m <= 0):
//   theta^_i(x_i) = theta_i(x_i) + sum_{k in N(i)} m_{k->i}(x_i)
//   m_{i->j}(x_j) = max_{x_i} [ gamma_i theta^_i(x_i) - m_{j->i}(x_i) + theta_ij(x_i, x_j) ]
//                   - (the max over x_j, so that max m = 0).
// One iteration is a forward pass (i = 0..n-1, each sending along its forward edges)
// and a backward pass (i = n-1..0, along its backward edges). A state with
// theta^_i = -inf has no support (as in arc consistency, every -inf is a sound proof
// that no assignment of nonzero probability has it) and sends -inf, so -inf - -inf
// never arises.
//
// Bound: with theta'_ij = theta_ij - m_{j->i}(x_i) - m_{i->j}(x_j), for every x the
// total sum_i theta^_i + sum_ij theta'_ij is the log score; splitting theta^_i as
// gamma_i theta^_i over the n_i chains through i gives
//   B = sum_{chains C} max_x [ sum_{i in C} gamma_i theta^_i(x_i) + sum_{ij in C} theta'_ij(x_i, x_j) ]
//     >= max_x sum_a log f_a(x_a),
// valid for any messages (the max of a sum is at most the sum of the maxes; states
// with no support are -inf on both sides), computed by max-sum along each chain after
// every iteration. TRW-S never increases B; the best (lowest) B is reported. At the
// optimum B is the value of the LP relaxation over the local polytope: on trees and
// forests, and on models whose relaxation is tight (e.g. attractive Potts), it is the
// largest log score.
//
// Decoding after every iteration, in VarId order:
//   x_i = argmax_s [ theta_i(s) + sum_{j < i} theta_ji(x_j, s) + sum_{j > i} m_{j->i}(s) ]
// (ties: the lowest state), scored exactly (FactorGraph::logScore with the evidence);
// the best labelling seen is kept. At the stop it is polished (`polish`) by iterated
// conditional modes (LocalSearchMap without restarts: each variable in turn to its best
// state given the others, until none changes), which never lowers its score; a gap that
// this closes ends the run as Converged.
//
// Results: method "trws", no marginals nor log Z; map with the assignment of the
// original variables, logScore, upperBound = B, exact = (B - logScore <= gapTolerance
// * max(1, |B|)), a certificate of optimality; stop: Converged (gap closed),
// BoundStalled (B improved by less than boundTolerance * max(1, |B|) over the last
// stallIterations iterations), IterationLimit or TimeLimit (checked between
// iterations, after the first); iterations, updates (messages), maxDiff (the largest
// message change of the last iteration; infinite when a state lost its support). A
// labelling of probability zero is reported with feasible = false. A model of
// probability zero throws InconsistentEvidence naming the evidence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"
#include "engine/graph/pairwise_log_model.h"

namespace loci {

struct TrwsMapParams {
  std::size_t maxIterations = 1000;                             // forward + backward passes
  double maxSeconds = std::numeric_limits<double>::infinity();  // wall-time limit of run()
  double gapTolerance = 1e-9;     // relative: certified when B - score <= this * max(1, |B|)
  double boundTolerance = 1e-9;   // relative improvement of B that counts as progress
  std::size_t stallIterations = 20;  // iterations without progress before stopping
  bool polish = true;                 // iterated conditional modes on the final labelling
};

class TrwsMap {
 public:
  using Params = TrwsMapParams;

  // Builds the pairwise form of g given e. Throws InvalidArgument for bad parameters,
  // InconsistentEvidence for a factor that is zero everywhere (after the evidence).
  TrwsMap(const FactorGraph& g, const Evidence& e = {}, Params p = {});

  // Runs from the current messages (zero at first) to a stop; see the header.
  InferenceResult run();

  const Params& params() const { return p_; }

 private:
  struct Node {
    std::vector<std::uint32_t> in, out;  // edges from earlier nodes, to later ones
    double gamma = 1.0;
  };

  void reparametrised(VarId i, std::vector<double>& out) const;  // theta^_i
  // Recomputes the message along edge e into its later end (forward) or earlier end;
  // returns its change.
  double send(std::uint32_t e, bool forward, const std::vector<double>& hat);
  double iterate();
  double bound();
  std::vector<std::size_t> decode() const;
  void polish(MapResult& best, double secondsLeft) const;
  [[noreturn]] void inconsistent(const std::string& where) const;

  Params p_;
  FactorGraph conditioned_;  // g given e: scores labellings
  std::size_t original_ = 0;
  std::vector<std::string> names_;  // of the encoding's variables
  PairwiseLogModel model_;
  std::vector<Node> nodes_;
  std::vector<std::size_t> fwdOff_, bwdOff_;  // m_{u->v} over x_v, m_{v->u} over x_u
  std::vector<double> msg_;
  std::string zeroReason_;
  std::vector<double> hat_, terms_, dp_;
};

}  // namespace loci
