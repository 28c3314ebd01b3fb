// LoopyBP's structural growth (extend): variables and factors appended in place, with
// every kept message, residual, belief and table carried over (see loopy_bp.h,
// "Structural growth"). Appending keeps the old variables' psi offsets and the old
// factors' table offsets (both are running sums in id order); only the variable-major
// edge arrays move, each old edge by its variable's shift.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/error.h"

namespace loci {

void LoopyBP::extend(const std::vector<Variable>& vars, const std::vector<Factor>& factors) {
  const std::size_t n0 = L_.numVariables(), nf0 = L_.numFactors();
  // Checked first, so that a refused call leaves the object as it was.
  std::vector<std::size_t> cards = graph().cards();
  for (const Variable& v : vars) {
    LOCI_REQUIRE(!graph().find(v.name()), "loopy BP: variable '" + v.name() + "' exists");
    cards.push_back(v.card());
  }
  for (const Factor& f : factors)
    for (std::size_t p = 0; p < f.arity(); ++p)
      LOCI_REQUIRE(f.vars()[p] < cards.size() && f.cards()[p] == cards[f.vars()[p]],
                   "loopy BP: an appended factor's scope does not match the graph");
  FactorGraph& g = ownedGraph();
  domainsValid_ = false;  // the underflow check's arc-consistent domains cover the old graph only
  for (const Variable& v : vars) g.addVariable(v);
  for (const Factor& f : factors) g.addFactor(f);

  BPLayout old = std::move(L_);
  L_ = BPLayout(g);
  const std::size_t n = L_.numVariables(), nf = L_.numFactors(), ne = L_.numEdges();
  // Edge arrays: an old variable's edges keep their order, the new factors' edges follow.
  const bool keepRes = resValid_ && res_.size() == old.numEdges() && cand_.size() == old.numMessageEntries();
  std::vector<double> msg(warm_ ? L_.numMessageEntries() : 0), res(keepRes ? ne : 0, 0.0);
  std::vector<double> cand(keepRes ? L_.numMessageEntries() : 0, 0.0);
  std::vector<PairEdge> pair(ne);
  std::vector<std::uint8_t> fast(ne, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    const std::uint32_t c = L_.card[v];
    const std::uint32_t kept = v < n0 ? old.degree(v) : 0;
    for (std::uint32_t k = 0; k < L_.degree(v); ++k) {
      const std::uint32_t e = L_.varEdgeBegin[v] + k;
      double* dst = msg.empty() ? nullptr : &msg[L_.msgOff[e]];
      if (k < kept) {
        const std::uint32_t oe = old.varEdgeBegin[v] + k;
        if (dst) std::copy_n(&msg_[old.msgOff[oe]], c, dst);
        if (keepRes) res[e] = res_[oe], std::copy_n(&cand_[old.msgOff[oe]], c, &cand[L_.msgOff[e]]);
        pair[e] = pair_[oe];
        fast[e] = fast_[oe];
      } else if (dst) {
        std::fill_n(dst, c, p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c);
      }
    }
  }
  msg_ = std::move(msg), res_ = std::move(res), cand_ = std::move(cand), pair_ = std::move(pair), fast_ = std::move(fast);
  if (!keepRes) resValid_ = false;
  // The binary fast path holds message offsets, which moved: reload those factors.
  for (std::size_t a = 0; a < nf0; ++a)
    if (L_.role[a] == FactorRole::Message && fast_[L_.factorEdges[L_.factorEdgeBegin[a]]]) loadFactor(a);

  table_.resize(L_.tableOff[nf], 0.0);
  logScale_.resize(nf, 0.0);
  psi_.resize(L_.psiOff[n], 0.0);
  psiLogScale_.resize(n, 0.0);
  prod_.resize(L_.psiOff[n], 0.0);
  for (std::size_t a = nf0; a < nf; ++a) loadFactor(a);
  for (VarId v = n0; v < n; ++v) {
    loadPsi(v);
    order_.push_back(static_cast<std::uint32_t>(v));
    dirty_.push_back(static_cast<std::uint32_t>(v));
  }
  for (std::size_t a = nf0; a < nf; ++a) {
    // An appended unary on an old variable changes that variable's psi.
    if (L_.role[a] == FactorRole::Unary && g.factor(a).vars()[0] < n0) loadPsi(g.factor(a).vars()[0]);
    for (VarId v : g.factor(a).vars()) dirty_.push_back(static_cast<std::uint32_t>(v));
  }
  fastVar_.assign(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    bool fv = L_.card[v] == 2;
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) fv = fv && fast_[e];
    fastVar_[v] = fv;
  }
  for (Work& w : work_) makeWork(w);
  marg_.resize(n);
  varTerm_.resize(n, 0.0);
  factorTerm_.resize(nf, 0.0);
}

}  // namespace loci
