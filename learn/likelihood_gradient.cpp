// The last step of every gradient of the Likelihood: factor weights to d/dv per path,
// through the normalisers' components and the factors' parameter uses.
#include <algorithm>

#include "dsl/ground/parameter_uses.h"
#include "learn/likelihood.h"
#include "learn/likelihood_group.h"

namespace loci::learn {

std::vector<std::vector<double>> Likelihood::zeroWeights(const Group& s) const {
  const FactorGraph& graph = s.g->model.graph;
  std::vector<std::vector<double>> w(graph.numFactors());
  for (std::size_t a = 0; a < w.size(); ++a)
    if (s.wanted[a]) w[a].assign(graph.factor(a).size(), 0.0);
  return w;
}

void Likelihood::backpropagate(const Group& s, std::vector<std::vector<double>>& w, std::vector<double>& gradient) const {
  const FactorGraph& graph = s.g->model.graph;
  // d log N(x_pa) = -E[sum_a d log f_a | x_pa]: W_a -= marginal of W_N(x_pa) p(x_tau | x_pa).
  for (const dsl::ChainComponent* c : s.normalised) {
    const std::size_t n = *c->normaliser;
    const Factor& nf = graph.factor(n);
    bool any = false;
    for (double x : w[n]) any = any || x != 0.0;
    if (!any) continue;
    Factor joint = nf;  // 1/Z(x_pa) times the component's factors: p(x_tau | x_pa)
    for (std::size_t a : c->factors) joint *= graph.factor(a);
    // W_N has either sign and factors hold no negative entries: its two parts apart.
    std::vector<double> plus(w[n].size()), minus(w[n].size());
    for (std::size_t i = 0; i < w[n].size(); ++i) {
      plus[i] = std::max(w[n][i], 0.0);
      minus[i] = std::max(-w[n][i], 0.0);
    }
    const Factor jp = joint * Factor(nf.vars(), nf.cards(), std::move(plus));
    const Factor jm = joint * Factor(nf.vars(), nf.cards(), std::move(minus));
    for (std::size_t a : c->factors) {
      if (!s.wanted[a]) continue;
      const Factor mp = jp.sumMarginal(graph.factor(a).vars()), mm = jm.sumMarginal(graph.factor(a).vars());
      for (std::size_t i = 0; i < mp.size(); ++i) w[a][i] -= mp[i] - mm[i];
    }
  }
  const std::vector<double> local = s.localValues(values_);
  std::vector<double> g(local.size(), 0.0);
  for (std::size_t a : s.dependent)
    for (std::size_t u : s.usesOf[a]) dsl::ParameterUses::accumulate(s.uses()[u], local, w[a], g);
  for (std::size_t k = 0; k < g.size(); ++k)
    if (s.g->toValue[k] != TrainingGroup::kUnread) gradient[s.g->toValue[k]] += g[k];
}

}  // namespace loci::learn
