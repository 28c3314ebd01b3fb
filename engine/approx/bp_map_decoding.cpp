// LoopyBP's MAP assignment after max-product: variables decoded one at a time, in
// breadth-first order of the graph, each by its max-marginal given those decoded so far
// (the rule and its tie-break are in loopy_bp.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

using bp::kNegInf;
using bp::toLogValue;

template <bool Log>
void LoopyBP::decodeMap(InferenceResult& r) {
  const std::size_t n = L_.numVariables(), mc = L_.maxCard;
  const double* M = msg_.data();
  std::vector<std::size_t> x(n, 0);
  std::vector<std::uint8_t> fixed(n, 0), queued(n, 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(n);
  std::vector<double> score(mc), best(mc);
  double* cav = work_[0].cav.data();
  for (std::uint32_t root = 0; root < n; ++root) {
    if (queued[root]) continue;
    queue.clear();
    queue.push_back(root);
    queued[root] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::uint32_t v = queue[qi], c = L_.card[v];
      for (std::uint32_t s = 0; s < c; ++s) score[s] = toLogValue<Log>(psi_[L_.psiOff[v] + s]);
      for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
        const std::uint32_t a = L_.edgeFactor[e], k = L_.edgePos[e], fb = L_.factorEdgeBegin[a], ar = L_.arity(a);
        const Factor& f = graph().factor(a);
        bool ok = true;
        for (std::uint32_t p = 0; p < ar; ++p) {
          work_[0].states[p] = 0;
          const std::uint32_t e2 = L_.factorEdges[fb + p], j = L_.edgeVar[e2];
          if (p != k && !fixed[j]) ok = ok && cavity<Log>(j, e2, M, cav + p * mc);
        }
        std::fill(best.begin(), best.begin() + c, kNegInf);
        const double* T = &table_[L_.tableOff[a]];
        for (std::size_t idx = 0; ok && idx < f.size(); ++idx) {
          double val = toLogValue<Log>(T[idx]);
          for (std::uint32_t p = 0; p < ar && val != kNegInf; ++p) {
            if (p == k) continue;
            const VarId j = f.vars()[p];
            if (fixed[j]) val = work_[0].states[p] == x[j] ? val : kNegInf;
            else val += toLogValue<Log>(cav[p * mc + work_[0].states[p]]);
          }
          best[work_[0].states[k]] = std::max(best[work_[0].states[k]], val);
          for (std::uint32_t p = 0; p < ar; ++p) {
            if (++work_[0].states[p] < f.cards()[p]) break;
            work_[0].states[p] = 0;
          }
        }
        for (std::uint32_t s = 0; s < c; ++s) score[s] += best[s];
        for (std::uint32_t p = 0; p < ar; ++p) {
          const std::uint32_t j = L_.edgeVar[L_.factorEdges[fb + p]];
          if (!queued[j]) {
            queued[j] = 1;
            queue.push_back(j);
          }
        }
      }
      const double top = *std::max_element(score.begin(), score.begin() + c);
      std::size_t pick = 0;
      if (top != kNegInf)
        while (score[pick] < top - 1e-12 * std::max(1.0, std::abs(top))) ++pick;
      x[v] = pick;
      fixed[v] = 1;
    }
  }
  MapResult map;
  double s = graph().logScore(x);
  for (const auto& [v, st] : e_.hard())
    if (x[v] != st) s = kNegInf;
  for (const auto& [v, w] : e_.soft()) s += w[x[v]] > 0.0 ? std::log(w[x[v]]) : kNegInf;
  map.assignment = std::move(x);
  map.logScore = s;
  map.feasible = s > kNegInf;
  map.exact = false;
  r.map = std::move(map);
}

template void LoopyBP::decodeMap<false>(InferenceResult&);
template void LoopyBP::decodeMap<true>(InferenceResult&);

}  // namespace loci
