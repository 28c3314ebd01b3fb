// Tree-reweighted belief propagation (Wainwright, Jaakkola, Willsky 2005) on any factor
// graph: convergent-in-practice marginals and an upper bound on log Z.
//
// The model is first put in pairwise form. The evidence is applied (condition()), then
// each factor of arity > 2 becomes a hidden variable over its table's nonzero entries,
// joined to each of its variables by a 0/1 consistency edge (HiddenVariableEncoding,
// engine/graph/hidden_variable_encoding.h): an exactly equivalent pairwise model, so
// the bound below, valid for it, bounds the original log Z. Then psi_i = product of
// i's unary factors (a hidden variable's: its factor's nonzero entries), theta_e = log
// of the product of every factor on the pair e = {u, v}; constants go to log Z. The
// variables, edges and rho below are the encoding's (hidden variables after the
// original ones); the results hold the original variables only.
//
// Edge appearance probabilities rho_e: the share of Params::spanningTrees random
// spanning forests that hold e, each the minimum spanning forest under i.i.d. uniform
// edge weights (Kruskal) from a SeededRandom seeded by Params::seed, the consistency
// edges of the hidden variables taken before the others (a forest holding all of a
// hidden variable's edges treats its factor exactly; measured: a tighter bound), all
// trees of equal weight; an edge no sampled tree holds gets one more tree built around
// it, so every rho_e > 0. rho is then a point of the spanning-tree polytope (a convex
// combination of spanning forests), which the bound needs. On a forest every rho_e = 1 and TRW is BP.
//
// Update equations (log domain, m_{e->v} the message of edge e into v, N(v) its edges):
//   cavity   c_{u\e}(x_u) = log psi_u(x_u) + sum_{e' in N(u), e' != e} rho_e' log m_{e'->u}(x_u)
//                           + (rho_e - 1) log m_{e->u}(x_u)
//   message  log m_{e->v}(x_v) = LSE_{x_u} [ theta_e(x_u, x_v) / rho_e + c_{u\e}(x_u) ] + const
//   belief   log b_v(x_v) = log psi_v(x_v) + sum_{e in N(v)} rho_e log m_{e->v}(x_v) + const
//            log b_e(x_u, x_v) = theta_e / rho_e + c_{u\e}(x_u) + c_{v\e}(x_v) + const
// Messages are normalised to LSE 0. A state that a message rules out (log m = -inf) is
// ruled out of the cavity too (m^{rho-1} would be 0 * inf), consistent with its belief 0.
// Damping d mixes in the log domain, log m <- (1 - d) log m_new + d log m_old, then
// renormalises (the fixed points are undamped TRW's). Schedule: sequential, variable by
// variable in VarId order, each variable's incoming messages in edge order. The change
// of a message is the largest absolute difference of its linear entries; a run has
// converged when no message changed by more than the tolerance during a pass. The time
// limit is checked between passes.
//
// Bound: at the pseudo-marginals b,
//   log Z_TRW = sum_i E_{b_i}[log psi_i] + sum_e E_{b_e}[theta_e]
//             + sum_e rho_e H(b_e) + sum_i (1 - sum_{e in N(i)} rho_e) H(b_i),
// the value of a concave problem over the local polytope whose maximum is >= log Z;
// at a converged fixed point b is that maximiser, so InferenceResult::logZ is an upper
// bound on log Z (exact on forests). A run that stopped for a limit reports the value at
// its last iterate, which need not bound log Z: check InferenceResult::stop.
//
// Results: method "trw", marginals b_i of the original variables, logZ as above (the
// hidden variables' terms included), underflow (zeros that arc consistency does not
// explain), no factor marginals, stop
// (Converged, IterationLimit, TimeLimit), iterations (passes), updates (messages),
// maxDiff. An all-zero message, belief or factor throws InconsistentEvidence naming the
// evidence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

struct TreeReweightedBPParams {
  double damping = 0.0;      // weight of the old message (log domain), in [0, 1)
  double tolerance = 1e-9;   // on the largest message change in a pass
  std::size_t maxIterations = 10000;                            // passes
  double maxSeconds = std::numeric_limits<double>::infinity();  // wall-time limit of run()
  std::size_t spanningTrees = 100;  // random spanning forests averaged into rho (>= 1)
  std::uint64_t seed = 1;           // for the spanning forests
};

class TreeReweightedBP {
 public:
  using Params = TreeReweightedBPParams;

  // An edge of the pairwise form (the encoding's variables): the pair u < v and its
  // appearance probability.
  struct Edge {
    VarId u = 0, v = 0;
    double rho = 1.0;
  };

  // Builds the pairwise form of g given e and the appearance probabilities. Throws
  // InvalidArgument for bad parameters, InconsistentEvidence for a factor that is zero
  // everywhere (after the evidence).
  TreeReweightedBP(const FactorGraph& g, const Evidence& e = {}, Params p = {});

  // Runs to convergence or a limit, from the current messages (uniform at first).
  // Throws InconsistentEvidence when the evidence has probability zero.
  InferenceResult run();

  const std::vector<Edge>& edges() const { return edges_; }
  const Params& params() const { return p_; }
  void print(std::ostream& os) const;

 private:
  struct Slot {  // edge e seen from one of its variables
    std::uint32_t edge;
    bool isU;  // the variable is e's u
  };

  void buildPairwise(const FactorGraph& gc);
  void sampleAppearance();
  // Cavity of variable w (an end of edge e) without e, into out (card_[w] entries).
  void cavity(VarId w, std::uint32_t e, std::vector<double>& out) const;
  // Recomputes the message of edge e into `to`; returns its change.
  double updateMessage(std::uint32_t e, bool intoU);
  double pass();
  void fillResult(InferenceResult& r) const;
  double logBelief(VarId v, std::vector<double>& out) const;  // normalised; returns the LSE
  [[noreturn]] void inconsistent(const std::string& where) const;

  std::vector<std::string> names_;  // of the encoding's variables, for messages
  std::size_t original_ = 0;        // variables of the model; the rest are hidden
  FactorGraph encoded_;             // the pairwise encoding, for InferenceResult::underflow
  Params p_;
  std::vector<std::size_t> card_;
  std::vector<std::size_t> psiOff_;  // log psi_v at psiOff_[v]
  std::vector<double> logPsi_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> thetaOff_;  // theta_e at thetaOff_[e], index x_u * card_v + x_v
  std::vector<double> theta_;
  std::vector<std::size_t> msgU_, msgV_;  // offsets of log m_{e->u}, log m_{e->v}
  std::vector<double> msg_;
  std::vector<std::vector<Slot>> slots_;  // per variable
  double logConstant_ = 0.0;              // constant factors
  std::string zeroReason_;                // for InconsistentEvidence: names the evidence
  mutable std::vector<double> cav_, out_, terms_;
};

}  // namespace loci
