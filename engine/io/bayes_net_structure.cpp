#include "engine/io/bayes_net_structure.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace loci {

namespace {
std::string shortNumber(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", x);
  return b;
}
}  // namespace

double cptRowError(const Factor& f, std::size_t childPos) {
  std::size_t stride = 1;
  for (std::size_t i = 0; i < childPos; ++i) stride *= f.cards()[i];
  const std::size_t card = f.cards()[childPos];
  const std::size_t outer = f.size() / (stride * card);
  const Factor lin = f.toLinear();
  double worst = 0.0;
  for (std::size_t o = 0; o < outer; ++o)
    for (std::size_t i = 0; i < stride; ++i) {
      double s = 0.0;
      for (std::size_t c = 0; c < card; ++c) s += lin[o * stride * card + c * stride + i];
      worst = std::max(worst, std::abs(s - 1.0));
    }
  return worst;
}

BayesNetStructure findBayesNet(const FactorGraph& g, double tolerance) {
  BayesNetStructure out;
  const std::size_t n = g.numVariables(), m = g.numFactors();
  if (n != m) {
    out.refusal = std::to_string(m) + " factors for " + std::to_string(n) +
                  " variables (a Bayesian network has one conditional table per variable)";
    return out;
  }
  for (std::size_t a = 0; a < m; ++a)
    if (g.factor(a).arity() == 0) {
      out.refusal = "factor " + std::to_string(a) + " has an empty scope (it is no variable's conditional table)";
      return out;
    }
  out.child.assign(m, 0);
  std::vector<std::size_t> holders(n, 0);  // remaining factors holding each variable
  for (const Factor& f : g.factors())
    for (VarId v : f.vars()) ++holders[v];
  std::vector<bool> factorDone(m, false), varDone(n, false);
  std::vector<VarId> sinks;
  for (VarId v = 0; v < n; ++v)
    if (holders[v] == 1) sinks.push_back(v);
  std::size_t done = 0;
  while (!sinks.empty()) {
    const VarId v = sinks.back();
    sinks.pop_back();
    if (varDone[v] || holders[v] != 1) continue;
    std::size_t a = m;
    for (std::size_t b : g.factorsOf(v))
      if (!factorDone[b]) a = b;
    const Factor& f = g.factor(a);
    if (cptRowError(f, f.position(v)) > tolerance) continue;  // another sink of f may still be its child
    factorDone[a] = varDone[v] = true;
    out.child[a] = v;
    ++done;
    for (VarId u : f.vars())
      if (--holders[u] == 1 && !varDone[u]) sinks.push_back(u);
  }
  if (done == m) return out;
  std::size_t stuck = 0;
  while (factorDone[stuck]) ++stuck;
  std::string scope;
  for (VarId v : g.factor(stuck).vars()) scope += (scope.empty() ? "" : ", ") + g.variable(v).name();
  out.refusal = "factor " + std::to_string(stuck) + " (over " + scope +
                ") is not the conditional table of a variable that no other remaining factor holds: the factors "
                "form a cycle, or a table is not normalised over its child (rows must sum to 1 within " +
                shortNumber(tolerance) + ")";
  out.child.clear();
  return out;
}

std::string shortestDouble(double x) {
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

CptRows cptRows(const Factor& f0, VarId child) {
  const Factor f = f0.toLinear();
  CptRows r;
  r.child = child;
  for (VarId v : f.vars())
    if (v != child) r.parents.push_back(v);
  const std::size_t k = r.parents.size(), card = f.cards()[f.position(child)], stride = f.stride(child);
  std::vector<std::size_t> st(k, 0), pc(k), ps(k);
  for (std::size_t i = 0; i < k; ++i) {
    pc[i] = f.cards()[f.position(r.parents[i])];
    ps[i] = f.stride(r.parents[i]);
  }
  r.values.reserve(f.size());
  std::size_t base = 0;
  for (std::size_t row = 0; row < f.size() / card; ++row) {
    for (std::size_t c = 0; c < card; ++c) r.values.push_back(f[base + c * stride]);
    // Next parent row, the last parent fastest (an odometer over st).
    for (std::size_t l = k; l-- > 0;) {
      if (++st[l] < pc[l]) {
        base += ps[l];
        break;
      }
      st[l] = 0;
      base -= (pc[l] - 1) * ps[l];
    }
  }
  return r;
}

}  // namespace loci
