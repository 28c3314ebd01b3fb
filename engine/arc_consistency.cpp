#include "engine/arc_consistency.h"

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
  Domains d(n);
  for (VarId v = 0; v < n; ++v) d[v].assign(g.variable(v).card(), true);
  std::vector<std::uint8_t> hard(nf, 0), bits(nf, 0);
  std::deque<std::size_t> queue;
  std::vector<bool> queued(nf, false);
  for (std::size_t a = 0; a < nf; ++a) {
    const Factor& f = g.factor(a);
    if (f.arity() == 0) {
      if (isZero(f, 0)) return std::nullopt;
      continue;
    }
    if (!hasZero(f)) continue;
    hard[a] = 1;
    bits[a] = allBinary(f) ? 1 : 0;
    queued[a] = true;
    queue.push_back(a);
  }
  std::vector<std::vector<bool>> support;
  std::vector<std::size_t> states;
  // Removes the states of f's variable at position p that `supported` rejects; false
  // when its domain empties. Queues the other hard factors of a changed variable.
  auto prune = [&](std::size_t a, std::size_t p, auto supported) {
    const VarId v = g.factor(a).vars()[p];
    bool changed = false, any = false;
    for (std::size_t s = 0; s < d[v].size(); ++s) {
      if (d[v][s] && !supported(s)) {
        d[v][s] = false;
        changed = true;
      }
      any = any || d[v][s];
    }
    if (!any) return false;
    if (changed)
      for (std::size_t b : g.factorsOf(v))
        if (b != a && hard[b] && !queued[b]) {
          queued[b] = true;
          queue.push_back(b);
        }
    return true;
  };
  while (!queue.empty()) {
    const std::size_t a = queue.front();
    queue.pop_front();
    queued[a] = false;
    const Factor& f = g.factor(a);
    const std::size_t ar = f.arity();
    if (bits[a]) {
      // Entry index bit p = state of the variable at position p (first fastest).
      std::uint32_t freeMask = 0, fixedVal = 0;
      for (std::size_t p = 0; p < ar; ++p) {
        const auto& dv = d[f.vars()[p]];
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
        if (!prune(a, p, [&](std::size_t s) { return s == 1 ? s1 : s0; })) return std::nullopt;
      }
      continue;
    }
    support.assign(ar, {});
    for (std::size_t p = 0; p < ar; ++p) support[p].assign(f.cards()[p], false);
    states.assign(ar, 0);
    for (std::size_t idx = 0; idx < f.size(); ++idx) {
      bool inDomain = !isZero(f, idx);
      for (std::size_t p = 0; p < ar && inDomain; ++p) inDomain = d[f.vars()[p]][states[p]];
      if (inDomain)
        for (std::size_t p = 0; p < ar; ++p) support[p][states[p]] = true;
      for (std::size_t p = 0; p < ar; ++p) {  // first variable fastest, as the table
        if (++states[p] < f.cards()[p]) break;
        states[p] = 0;
      }
    }
    for (std::size_t p = 0; p < ar; ++p)
      if (!prune(a, p, [&](std::size_t s) { return bool(support[p][s]); })) return std::nullopt;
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
