// The pseudo-likelihood of the Likelihood: sum over complete records and variables of
// log p(x_i | x_-i), each conditional from the factors holding x_i.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "learn/learning_data.h"
#include "learn/likelihood.h"
#include "learn/likelihood_group.h"

namespace loci::learn {

namespace {

void requireComplete(const BoundRecord& r, const FactorGraph& g) {
  for (VarId v = 0; v < r.states.size(); ++v)
    if (r.states[v] == BoundRecord::kHidden)
      throw DataError(LearningData::variablePath(r.index, g.variable(v).name()),
                      "pseudo-likelihood needs complete records, and this variable is hidden (use --method ml or em)");
}

}  // namespace

double Likelihood::pseudoRecord(const Group& s, const std::vector<std::size_t>& x,
                                std::vector<std::vector<double>>* weights) const {
  const FactorGraph& graph = s.g->model.graph;
  double total = 0.0;
  std::vector<double> lp;
  std::vector<std::size_t> base;
  for (VarId v = 0; v < graph.numVariables(); ++v) {
    const auto& fs = graph.factorsOf(v);
    lp.assign(graph.variable(v).card(), 0.0);
    base.assign(fs.size(), 0);
    for (std::size_t k = 0; k < fs.size(); ++k) {
      const Factor& f = graph.factor(fs[k]);
      for (VarId u : f.vars())
        if (u != v) base[k] += x[u] * f.stride(u);
      const std::size_t stride = f.stride(v);
      for (std::size_t st = 0; st < lp.size(); ++st) lp[st] += s.logTables[fs[k]][base[k] + st * stride];
    }
    const double mx = *std::max_element(lp.begin(), lp.end());
    double z = 0.0;
    for (double l : lp) z += std::exp(l - mx);
    const double logZ = mx + std::log(z);
    total += lp[x[v]] - logZ;
    if (!weights) continue;
    for (std::size_t k = 0; k < fs.size(); ++k) {
      if (!s.wanted[fs[k]]) continue;
      std::vector<double>& w = (*weights)[fs[k]];
      const std::size_t stride = graph.factor(fs[k]).stride(v);
      w[base[k] + x[v] * stride] += 1.0;
      for (std::size_t st = 0; st < lp.size(); ++st) w[base[k] + st * stride] -= std::exp(lp[st] - logZ);
    }
  }
  return total;
}

double Likelihood::pseudoLogLikelihood(std::vector<double>* gradient) {
  if (gradient) gradient->assign(values_.size(), 0.0);
  double total = 0.0;
  for (Group& s : groups_) {
    std::vector<std::vector<double>> w;
    if (gradient) w = zeroWeights(s);
    for (const BoundRecord& r : s.g->records) {
      requireComplete(r, s.g->model.graph);
      total += pseudoRecord(s, r.states, gradient ? &w : nullptr);
    }
    if (gradient) backpropagate(s, w, *gradient);
  }
  return total;
}

std::vector<std::vector<double>> Likelihood::pseudoRecordGradients() {
  std::vector<std::vector<double>> out;
  for (Group& s : groups_) {
    for (const BoundRecord& r : s.g->records) {
      requireComplete(r, s.g->model.graph);
      std::vector<std::vector<double>> w = zeroWeights(s);
      pseudoRecord(s, r.states, &w);
      std::vector<double> g(values_.size(), 0.0);
      backpropagate(s, w, g);
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace loci::learn
