// Gibbs sampling from a factor graph, p(x) = (1/Z) prod_a f_a(x_a), with some
// variables optionally clamped: the chain a marginal estimator or a data sampler
// builds on.
//
// Update (single site, one sweep visits every free variable once, in VarId order or,
// with randomScan, in a fresh random order per sweep):
//   x_i ~ p(x_i | x_-i) ∝ prod_{a ∋ i} f_a(x_i, x_{a \ i})
// computed in the log domain (the log tables are summed, the largest is subtracted
// before exp), so no product underflows. Clamped variables keep their state.
//
// A chain starts at a state of positive probability: the one given to start(), or,
// by default, one found by LocalSearchMap (engine/approx/local_search_map.h) from all
// zeros; a start of probability zero is an InconsistentEvidence. The first sample()
// after a start runs burnIn sweeps, every later one thinning sweeps.
//
// Limits: the chain is exact only in the limit, and only when it can reach every
// state of positive probability; single-site moves cannot cross hard zeros that tie
// variables together (e.g. a variable defined as a function of others), so such
// models need blocked moves, which this sampler does not make.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/base/seeded_random.h"
#include "engine/graph/factor_graph.h"

namespace loci {

struct GibbsSamplerParams {
  std::uint64_t seed = 1;
  std::size_t burnIn = 100;   // sweeps before the first sample after a start
  std::size_t thinning = 10;  // sweeps between samples (at least one is run)
  bool randomScan = false;    // visit order of a sweep: VarId order, or shuffled per sweep
};

class GibbsSampler {
 public:
  using Params = GibbsSamplerParams;

  // Keeps a copy of g and its log tables: g may change or go afterwards.
  explicit GibbsSampler(const FactorGraph& g, Params p = {});

  // Clamps v to `state` (kept by every sweep) and moves the chain there; release
  // frees it again. Neither restarts the burn-in. A clamp can make the current state
  // impossible (logScore() == -inf): start() the chain again then.
  void clamp(VarId v, std::size_t state);
  void release(VarId v);
  // Sets the whole state (clamped variables take their clamp); InconsistentEvidence
  // when it has probability zero. Without an argument: a state found by local search.
  void start(std::vector<std::size_t> state);
  void start();

  // One sweep; starts the chain first if it has not been started.
  void sweep();
  // The chain's state after the burn-in (first call after a start) or thinning sweeps.
  const std::vector<std::size_t>& sample();
  const std::vector<std::size_t>& state() const { return x_; }
  // The normalised conditional p(x_v | x_-v) at the current state.
  std::vector<double> conditional(VarId v) const;
  // sum_a log f_a(x_a) at the current state (-inf when it is impossible).
  double logScore() const;
  std::size_t sweeps() const { return sweeps_; }
  const Params& params() const { return params_; }

 private:
  struct Slot {  // factor a seen from one of its variables
    std::size_t factor;
    std::size_t stride;
  };

  // log p~(x_v = s | x_-v) for every state s, into out.
  void logConditional(VarId v, std::vector<double>& out) const;
  void resample(VarId v);

  Params params_;
  SeededRandom rng_;
  FactorGraph graph_;                          // a copy, for local search starts
  std::vector<std::vector<double>> logTables_;  // per factor
  std::vector<std::vector<VarId>> scopes_;      // per factor
  std::vector<std::vector<std::size_t>> strides_;
  std::vector<std::vector<Slot>> slots_;        // per variable
  std::vector<std::size_t> cards_;
  std::vector<std::optional<std::size_t>> clamp_;
  std::vector<std::size_t> x_;
  std::vector<VarId> order_;
  mutable std::vector<double> scratch_;
  bool started_ = false;
  bool burnedIn_ = false;
  std::size_t sweeps_ = 0;
};

}  // namespace loci
