#include "engine/graph/hidden_variable_encoding.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "engine/base/error.h"

namespace loci {

namespace {

bool isNonzero(const Factor& f, std::size_t idx) {
  return f.space() == Space::Linear ? f[idx] != 0.0 : f[idx] != -std::numeric_limits<double>::infinity();
}

// A name for a's hidden variable that no variable of g has.
std::string hiddenName(const FactorGraph& g, std::size_t a) {
  std::string name = "#factor" + std::to_string(a);
  while (g.find(name)) name += '#';
  return name;
}

bool scopeWithin(const Factor& a, const Factor& b) {
  return std::includes(b.vars().begin(), b.vars().end(), a.vars().begin(), a.vars().end());
}

// For each factor, the host it is absorbed into (see the header), or itself.
std::vector<std::size_t> hosts(const FactorGraph& g) {
  const std::size_t m = g.numFactors();
  std::vector<std::size_t> host(m);
  std::iota(host.begin(), host.end(), 0);
  // The factor that a's scope lies within, preferring the larger scope, then the lower
  // index; a itself when there is none (a maximal factor).
  auto within = [&](std::size_t a) {
    std::size_t best = a;
    const Factor& f = g.factor(a);
    for (std::size_t b : g.factorsOf(f.vars()[0])) {
      const Factor& c = g.factor(b);
      if (b == a || c.arity() <= 2 || !scopeWithin(f, c)) continue;
      const std::size_t bestArity = g.factor(best).arity();
      if (c.arity() > bestArity || (c.arity() == bestArity && b < best)) best = b;
    }
    return best;
  };
  for (std::size_t a = 0; a < m; ++a)
    if (g.factor(a).arity() >= 2)
      while (host[a] != within(host[a])) host[a] = within(host[a]);
  return host;
}

}  // namespace

HiddenVariableEncoding::HiddenVariableEncoding(const FactorGraph& g) : original_(g.numVariables()) {
  for (const Variable& v : g.variables()) pairwise_.addVariable(v);
  const std::vector<std::size_t> host = hosts(g);
  std::vector<Factor> merged(g.numFactors());
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor& f = g.factor(a);
    if (host[a] == a) {
      if (f.arity() <= 2) pairwise_.addFactor(f);
      if (f.arity() > 2 && merged[a].arity() == 0) merged[a] = f;  // hosted ones multiply in below
      continue;
    }
    Factor& h = merged[host[a]];
    if (h.arity() == 0) h = g.factor(host[a]);
    h = h.space() == f.space() ? h * f : h.toLog() * f.toLog();
  }
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor& f = merged[a];
    if (host[a] != a || f.arity() <= 2) continue;
    std::vector<std::size_t> entries;  // a's nonzero entries: the hidden states
    std::vector<double> phi;
    for (std::size_t idx = 0; idx < f.size(); ++idx)
      if (isNonzero(f, idx)) {
        entries.push_back(idx);
        phi.push_back(f[idx]);
      }
    if (entries.empty())
      throw InconsistentEvidence("factor " + std::to_string(a) + " is zero everywhere (Z = 0)");
    const std::size_t k = entries.size();
    const VarId h = pairwise_.addVariable(Variable(hiddenName(pairwise_, a), k));
    factorOf_.push_back(a);
    pairwise_.addFactor(Factor({h}, {k}, std::move(phi), f.space()));
    for (std::size_t p = 0; p < f.arity(); ++p) {
      const VarId j = f.vars()[p];
      const std::size_t cj = f.cards()[p], stride = f.stride(j);
      std::vector<double> c(k * cj, 0.0);  // c(h = i, x_j) at i + k * x_j
      for (std::size_t i = 0; i < k; ++i) c[i + k * ((entries[i] / stride) % cj)] = 1.0;
      pairwise_.addFactor(Factor({h, j}, {k, cj}, std::move(c)));
    }
  }
}

}  // namespace loci
