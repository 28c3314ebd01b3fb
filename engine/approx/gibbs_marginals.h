// Marginals by Gibbs sampling (GibbsSampler chains) with their Monte-Carlo standard
// errors: the approximation that is exact in the limit, for models where BP fails.
//
// Estimator: chains independent chains (chain c seeded with seed + c, started by
// GibbsSampler's local search, burnIn sweeps, then one sample every `thinning` sweeps).
// Each chain's samples are cut into `batches` consecutive batches of
// B = ceil(samples / batches) samples (so a chain draws batches * B >= samples), and
//   p_hat_v(x) = mean over all K = chains * batches batch means of 1[x_v = x],
//   se_v(x)    = sd of those K batch means / sqrt(K)        (batch means, pooled over chains)
// which accounts for autocorrelation within a chain when a batch is much longer than
// the chain's mixing time. Evidence goes through condition(), and its hard clamps are
// clamped in the chains. With threads > 1 the chains run in parallel, each into its own
// counts, combined in chain order: the result is the same at any thread count.
//
// Result: method "gibbs", marginals p_hat, no log Z, stop IterationLimit (the samples
// asked for were drawn), iterations = sweeps per chain; stdError holds se_v(x).
// Limits are GibbsSampler's: single-site moves cannot cross hard zeros that tie
// variables together, and se is meaningful only for a chain that mixes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"
#include "engine/graph/inference_result.h"

namespace loci {

struct GibbsMarginalsParams {
  std::size_t samples = 10000;  // per chain, after the burn-in
  std::size_t burnIn = 1000;    // sweeps before a chain's first sample
  std::size_t thinning = 1;     // sweeps between samples
  std::size_t chains = 4;
  std::size_t batches = 25;     // batch means per chain, for the standard error (>= 2 in all)
  std::uint64_t seed = 1;       // chain c uses seed + c
  std::size_t threads = 1;      // chains run in parallel (0: one per hardware thread)
};

struct GibbsMarginalsResult {
  InferenceResult inference;
  std::vector<std::vector<double>> stdError;  // per VarId and state: Monte-Carlo standard error
  std::size_t samplesPerChain = 0;            // batches * batch length
};

class GibbsMarginals {
 public:
  using Params = GibbsMarginalsParams;

  // Throws InvalidArgument for bad parameters.
  explicit GibbsMarginals(Params p = {});

  // Throws InconsistentEvidence when no chain can start (no state of positive probability found).
  GibbsMarginalsResult run(const FactorGraph& g, const Evidence& e = {}) const;

  const Params& params() const { return p_; }

 private:
  Params p_;
};

}  // namespace loci
