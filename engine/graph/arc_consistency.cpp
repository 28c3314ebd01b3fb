#include "engine/graph/arc_consistency.h"

#include <cstdint>
#include <deque>
#include <limits>

namespace loci {

namespace {

bool isZero(const Factor& f, std::size_t idx) {
  return f.space() == Space::Linear ? f[idx] == 0.0 : f[idx] == -std::numeric_limits<double>::infinity();
}

// Only a factor with a zero entry can remove a state (with every domain nonempty, an
// all-positive table supports every state).
bool hasZero(const Factor& f) {
  for (std::size_t i = 0; i < f.size(); ++i)
    if (isZero(f, i)) return true;
  return false;
}

// Binary scope of at most this many variables: the revision enumerates only the
// entries inside the domains, as bit patterns.
constexpr std::size_t kMaxBitArity = 24;

bool allBinary(const Factor& f) {
  if (f.arity() > kMaxBitArity) return false;
  for (std::size_t c : f.cards())
    if (c != 2) return false;
  return true;
}

}  // namespace

std::optional<ArcConsistency::Domains> ArcConsistency::run(const FactorGraph& g) {
  const std::size_t n = g.numVariables(), nf = g.numFactors();
  // Domains flat: state s of v is allowed[offset[v] + s].
  std::vector<std::size_t> offset(n + 1, 0);
  for (VarId v = 0; v < n; ++v) offset[v + 1] = offset[v] + g.variable(v).card();
  std::vector<std::uint8_t> allowed(offset[n], 1);
  std::vector<std::uint8_t> hard(nf, 0), bits(nf, 0);
  std::deque<std::size_t> queue;
  std::vector<std::uint8_t> queued(nf, 0);
  for (std::size_t a = 0; a < nf; ++a) {
    const Factor& f = g.factor(a);
    if (f.arity() == 0) {
      if (isZero(f, 0)) return std::nullopt;
      continue;
    }
    if (!hasZero(f)) continue;
    hard[a] = 1;
    bits[a] = allBinary(f) ? 1 : 0;
    queued[a] = 1;
    queue.push_back(a);
  }
  std::vector<std::uint8_t> support;
  std::vector<std::size_t> states, supportOffset;
  // Removes the states of v that `supported` rejects; false when its domain empties.
  // Queues the other hard factors of v when it changed.
  auto prune = [&](std::size_t a, VarId v, auto supported) {
    bool changed = false, any = false;
    for (std::size_t s = 0; s < offset[v + 1] - offset[v]; ++s) {
      std::uint8_t& x = allowed[offset[v] + s];
      if (x && !supported(s)) {
        x = 0;
        changed = true;
      }
      any = any || x;
    }
    if (!any) return false;
    if (changed)
      for (std::size_t b : g.factorsOf(v))
        if (b != a && hard[b] && !queued[b]) {
          queued[b] = 1;
          queue.push_back(b);
        }
    return true;
  };
  while (!queue.empty()) {
    const std::size_t a = queue.front();
    queue.pop_front();
    queued[a] = 0;
    const Factor& f = g.factor(a);
    const std::size_t ar = f.arity();
    const VarId* vars = f.vars().data();
    if (bits[a]) {
      // Entry index bit p = state of the variable at position p (first fastest).
      std::uint32_t freeMask = 0, fixedVal = 0;
      for (std::size_t p = 0; p < ar; ++p) {
        const std::uint8_t* dv = &allowed[offset[vars[p]]];
        if (dv[0] && dv[1]) freeMask |= std::uint32_t{1} << p;
        else if (dv[1]) fixedVal |= std::uint32_t{1} << p;
      }
      // Over the supported entries: bits seen as 1 (one) and as 0 (zero).
      std::uint32_t one = 0, zero = 0;
      bool anySupported = false;
      std::uint32_t sub = 0;
      do {
        const std::uint32_t idx = fixedVal | sub;
        if (!isZero(f, idx)) {
          anySupported = true;
          one |= idx;
          zero |= ~idx;
        }
        sub = (sub - freeMask) & freeMask;
      } while (sub != 0);
      if (!anySupported) return std::nullopt;
      for (std::size_t p = 0; p < ar; ++p) {
        if (!((freeMask >> p) & 1)) continue;  // a fixed state is supported by any supported entry
        const bool s1 = (one >> p) & 1, s0 = (zero >> p) & 1;
        if (s0 && s1) continue;
        if (!prune(a, vars[p], [&](std::size_t s) { return s == 1 ? s1 : s0; })) return std::nullopt;
      }
      continue;
    }
    supportOffset.assign(ar + 1, 0);
    for (std::size_t p = 0; p < ar; ++p) supportOffset[p + 1] = supportOffset[p] + f.cards()[p];
    support.assign(supportOffset[ar], 0);
    states.assign(ar, 0);
    for (std::size_t idx = 0; idx < f.size(); ++idx) {
      bool inDomain = !isZero(f, idx);
      for (std::size_t p = 0; p < ar && inDomain; ++p) inDomain = allowed[offset[vars[p]] + states[p]];
      if (inDomain)
        for (std::size_t p = 0; p < ar; ++p) support[supportOffset[p] + states[p]] = 1;
      for (std::size_t p = 0; p < ar; ++p) {  // first variable fastest, as the table
        if (++states[p] < f.cards()[p]) break;
        states[p] = 0;
      }
    }
    for (std::size_t p = 0; p < ar; ++p)
      if (!prune(a, vars[p], [&](std::size_t s) { return support[supportOffset[p] + s] != 0; })) return std::nullopt;
  }
  Domains d(n);
  for (VarId v = 0; v < n; ++v) d[v].assign(allowed.begin() + offset[v], allowed.begin() + offset[v + 1]);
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

bool ArcConsistency::anyZero(const std::vector<std::vector<double>>& marginals) {
  for (const auto& m : marginals)
    for (double p : m)
      if (p == 0.0) return true;
  return false;
}

std::vector<std::pair<VarId, std::size_t>> ArcConsistency::keptZeros(const std::optional<Domains>& domains,
                                                                     const std::vector<std::vector<double>>& marginals) {
  std::vector<std::pair<VarId, std::size_t>> out;
  if (!domains) return out;
  for (VarId v = 0; v < marginals.size() && v < domains->size(); ++v)
    for (std::size_t s = 0; s < marginals[v].size(); ++s)
      if (marginals[v][s] == 0.0 && (*domains)[v][s]) out.emplace_back(v, s);
  return out;
}

}  // namespace loci
