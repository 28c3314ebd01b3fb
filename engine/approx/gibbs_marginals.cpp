#include "engine/approx/gibbs_marginals.h"

#include <cmath>
#include <optional>

#include "engine/approx/gibbs_sampler.h"
#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "engine/base/thread_pool.h"

namespace loci {

GibbsMarginals::GibbsMarginals(Params p) : p_(p) {
  LOCI_REQUIRE(p_.chains >= 1, "gibbs: at least one chain is needed");
  LOCI_REQUIRE(p_.batches >= 1 && p_.chains * p_.batches >= 2,
               "gibbs: the standard error needs at least two batches in all (chains * batches >= 2)");
  LOCI_REQUIRE(p_.samples >= p_.batches, "gibbs: samples per chain must be at least the number of batches");
  LOCI_REQUIRE(p_.thinning >= 1, "gibbs: thinning must be at least 1");
}

GibbsMarginalsResult GibbsMarginals::run(const FactorGraph& g, const Evidence& e) const {
  const Stopwatch clock;
  std::optional<FactorGraph> conditioned;
  if (!e.empty()) conditioned = condition(g, e);
  const FactorGraph& gc = conditioned ? *conditioned : g;
  const std::size_t n = gc.numVariables(), len = (p_.samples + p_.batches - 1) / p_.batches;
  std::vector<std::size_t> offset(n + 1, 0);
  for (VarId v = 0; v < n; ++v) offset[v + 1] = offset[v] + gc.variable(v).card();
  // counts[c * batches + b][offset[v] + x]: samples of batch b of chain c with x_v = x.
  std::vector<std::vector<std::uint32_t>> counts(p_.chains * p_.batches, std::vector<std::uint32_t>(offset[n], 0));
  ThreadPool pool(std::min(ThreadPool::resolve(p_.threads), p_.chains));
  pool.run(p_.chains, [&](std::size_t c, std::size_t) {
    GibbsSamplerParams sp;
    sp.seed = p_.seed + c;
    sp.burnIn = p_.burnIn;
    sp.thinning = p_.thinning;
    GibbsSampler chain(gc, sp);
    for (const auto& [v, s] : e.hard()) chain.clamp(v, s);
    for (std::size_t b = 0; b < p_.batches; ++b) {
      std::vector<std::uint32_t>& cnt = counts[c * p_.batches + b];
      for (std::size_t k = 0; k < len; ++k) {
        const std::vector<std::size_t>& x = chain.sample();
        for (VarId v = 0; v < n; ++v) ++cnt[offset[v] + x[v]];
      }
    }
  });
  GibbsMarginalsResult out;
  out.samplesPerChain = len * p_.batches;
  InferenceResult& r = out.inference;
  r.method = "gibbs";
  r.stop = StopReason::IterationLimit;
  r.iterations = p_.burnIn + (out.samplesPerChain - 1) * p_.thinning;  // sweeps per chain
  r.marginals.resize(n);
  out.stdError.resize(n);
  const double k = double(counts.size());
  for (VarId v = 0; v < n; ++v) {
    const std::size_t card = gc.variable(v).card();
    r.marginals[v].assign(card, 0.0);
    out.stdError[v].assign(card, 0.0);
    for (std::size_t x = 0; x < card; ++x) {
      double sum = 0.0, sq = 0.0;
      for (const auto& cnt : counts) {
        const double m = double(cnt[offset[v] + x]) / double(len);
        sum += m;
        sq += m * m;
      }
      const double mean = sum / k, var = std::max(0.0, (sq - k * mean * mean) / (k - 1.0));
      r.marginals[v][x] = mean;
      out.stdError[v][x] = std::sqrt(var / k);
    }
  }
  r.seconds = clock.seconds();
  return out;
}

}  // namespace loci
