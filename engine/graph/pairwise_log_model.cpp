#include "engine/graph/pairwise_log_model.h"

#include <algorithm>
#include <map>
#include <utility>

#include "engine/base/error.h"

namespace loci {

PairwiseLogModel::PairwiseLogModel(const FactorGraph& g, const std::string& who) {
  const std::size_t n = g.numVariables();
  card = g.cards();
  psiOff.assign(n + 1, 0);
  for (VarId v = 0; v < n; ++v) psiOff[v + 1] = psiOff[v] + card[v];
  logPsi.assign(psiOff[n], 0.0);
  std::map<std::pair<VarId, VarId>, std::size_t> edgeOf;
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor f = g.factor(a).toLog();
    if (f.arity() == 0) {
      logConstant += f[0];
    } else if (f.arity() == 1) {
      const VarId v = f.vars()[0];
      for (std::size_t x = 0; x < card[v]; ++x) logPsi[psiOff[v] + x] += f[x];
    } else if (f.arity() == 2) {
      const VarId u = std::min(f.vars()[0], f.vars()[1]), v = std::max(f.vars()[0], f.vars()[1]);
      auto [it, fresh] = edgeOf.emplace(std::make_pair(u, v), edges.size());
      if (fresh) {
        edges.push_back(Edge{u, v});
        thetaOff.push_back(theta.size());
        theta.resize(theta.size() + card[u] * card[v], 0.0);
      }
      double* t = theta.data() + thetaOff[it->second];
      const std::size_t su = f.stride(u), sv = f.stride(v);
      for (std::size_t xu = 0; xu < card[u]; ++xu)
        for (std::size_t xv = 0; xv < card[v]; ++xv) t[xu * card[v] + xv] += f[xu * su + xv * sv];
    } else {
      throw InvalidArgument(who + ": factor " + std::to_string(a) + " of the encoding has arity " +
                            std::to_string(f.arity()) + " (the hidden-variable encoding is pairwise)");
    }
  }
}

}  // namespace loci
