#include "engine/arc_consistency.h"

#include <deque>
#include <limits>

namespace loci {

std::optional<ArcConsistency::Domains> ArcConsistency::run(const FactorGraph& g) {
  const std::size_t n = g.numVariables(), nf = g.numFactors();
  Domains d(n);
  for (VarId v = 0; v < n; ++v) d[v].assign(g.variable(v).card(), true);
  std::deque<std::size_t> queue;
  std::vector<bool> queued(nf, true);
  for (std::size_t a = 0; a < nf; ++a) queue.push_back(a);
  std::vector<std::vector<bool>> support;
  std::vector<std::size_t> states;
  while (!queue.empty()) {
    const std::size_t a = queue.front();
    queue.pop_front();
    queued[a] = false;
    const Factor& f = g.factor(a);
    const std::size_t ar = f.arity();
    if (ar == 0) {
      if (f.space() == Space::Linear ? f[0] == 0.0 : f[0] == -std::numeric_limits<double>::infinity())
        return std::nullopt;
      continue;
    }
    support.assign(ar, {});
    for (std::size_t p = 0; p < ar; ++p) support[p].assign(f.cards()[p], false);
    states.assign(ar, 0);
    for (std::size_t idx = 0; idx < f.size(); ++idx) {
      const bool nonzero = f.space() == Space::Linear ? f[idx] > 0.0 : f[idx] > -std::numeric_limits<double>::infinity();
      bool inDomain = nonzero;
      for (std::size_t p = 0; p < ar && inDomain; ++p) inDomain = d[f.vars()[p]][states[p]];
      if (inDomain)
        for (std::size_t p = 0; p < ar; ++p) support[p][states[p]] = true;
      for (std::size_t p = 0; p < ar; ++p) {  // first variable fastest, as the table
        if (++states[p] < f.cards()[p]) break;
        states[p] = 0;
      }
    }
    for (std::size_t p = 0; p < ar; ++p) {
      const VarId v = f.vars()[p];
      bool changed = false, any = false;
      for (std::size_t s = 0; s < d[v].size(); ++s) {
        if (d[v][s] && !support[p][s]) {
          d[v][s] = false;
          changed = true;
        }
        any = any || d[v][s];
      }
      if (!any) return std::nullopt;
      if (!changed) continue;
      for (std::size_t b : g.factorsOf(v))
        if (b != a && !queued[b]) {
          queued[b] = true;
          queue.push_back(b);
        }
    }
  }
  return d;
}

std::optional<Evidence> ArcConsistency::forcedStates(const FactorGraph& g) {
  const auto d = run(g);
  if (!d) return std::nullopt;
  Evidence e;
  for (VarId v = 0; v < g.numVariables(); ++v) {
    std::size_t count = 0, last = 0;
    for (std::size_t s = 0; s < (*d)[v].size(); ++s)
      if ((*d)[v][s]) {
        ++count;
        last = s;
      }
    if (count == 1 && (*d)[v].size() > 1) e.clamp(v, last);
  }
  return e;
}

}  // namespace loci
