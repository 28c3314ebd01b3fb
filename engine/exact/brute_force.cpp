#include "engine/exact/brute_force.h"
#include "engine/base/stopwatch.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {

InferenceResult BruteForce::run(const FactorGraph& g0, const Evidence& e) const {
  const Stopwatch clock;
  const FactorGraph g = e.empty() ? g0 : condition(g0, e);
  const auto cards = g.cards();
  const std::size_t total = tableSize(cards);
  if (total > params_.maxStates)
    throw ModelTooLarge("brute force: " + std::to_string(total) + " joint states exceed the limit of " +
                        std::to_string(params_.maxStates));
  constexpr double kNegInf = -std::numeric_limits<double>::infinity();
  const std::size_t n = g.numVariables();

  // Pass 1: the largest log score (for a stable log-sum-exp) and the MAP.
  std::vector<std::size_t> x(n, 0), best(n, 0);
  double bestScore = kNegInf;
  auto advance = [&]() {
    for (std::size_t v = 0; v < n; ++v) {
      if (++x[v] < cards[v]) return;
      x[v] = 0;
    }
  };
  std::vector<double> scores(total);
  for (std::size_t i = 0; i < total; ++i, advance()) {
    scores[i] = g.logScore(x);
    if (scores[i] > bestScore) {
      bestScore = scores[i];
      best = x;
    }
  }
  if (bestScore == kNegInf)
    throw InconsistentEvidence("brute force: " + zeroProbabilityReason(g0, e));

  // Pass 2: weights relative to the maximum.
  InferenceResult r;
  r.method = "brute";  // the --method name (docs/cli.md)
  r.marginals.resize(n);
  for (std::size_t v = 0; v < n; ++v) r.marginals[v].assign(cards[v], 0.0);
  std::vector<Factor> fm;
  for (const Factor& f : g0.factors()) fm.push_back(Factor::constant(f.vars(), f.cards(), 0.0));
  double z = 0.0;
  std::fill(x.begin(), x.end(), 0);
  for (std::size_t i = 0; i < total; ++i, advance()) {
    if (scores[i] == kNegInf) continue;
    const double w = std::exp(scores[i] - bestScore);
    z += w;
    for (std::size_t v = 0; v < n; ++v) r.marginals[v][x[v]] += w;
    for (Factor& f : fm) {
      std::size_t idx = 0, s = 1;
      for (std::size_t k = 0; k < f.arity(); ++k) {
        idx += x[f.vars()[k]] * s;
        s *= f.cards()[k];
      }
      f[idx] += w;
    }
  }
  for (auto& m : r.marginals)
    for (double& p : m) p /= z;
  for (Factor& f : fm)
    for (double& p : f.values()) p /= z;
  r.factorMarginals = std::move(fm);
  r.logZ = bestScore + std::log(z);
  MapResult map;
  map.assignment = best;
  map.logScore = bestScore;  // in the conditioned model, so logProbability = logScore - log Z
  map.logProbability = bestScore - *r.logZ;
  map.feasible = true;
  map.exact = true;
  r.map = map;
  r.stop = StopReason::Exact;
  r.seconds = clock.seconds();
  return r;
}

}  // namespace loci
