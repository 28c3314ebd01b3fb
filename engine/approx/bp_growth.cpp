// LoopyBP's structural growth (extend): variables and factors appended in place, with
// every kept message, residual, belief and table carried over (see loopy_bp.h,
// "Structural growth"). Appending keeps the old variables' psi offsets and the old
// factors' table offsets (both are running sums in id order). The edge slots grow in
// place (BPLayout::append): only the edges of a variable whose spare capacity ran out
// move, to fresh slots at the end, so an extend costs what it appends, amortised. When
// the holes those moves leave pass half the live edges, the layout is built afresh
// (compacted) and every array copied, each old edge by its variable and rank.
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
  auto cardOf = [&](std::size_t v) { return v < n0 ? graph().variable(static_cast<VarId>(v)).card() : vars[v - n0].card(); };
  for (const Variable& v : vars) LOCI_REQUIRE(!graph().find(v.name()), "loopy BP: variable '" + v.name() + "' exists");
  for (const Factor& f : factors)
    for (std::size_t p = 0; p < f.arity(); ++p)
      LOCI_REQUIRE(f.vars()[p] < n0 + vars.size() && f.cards()[p] == cardOf(f.vars()[p]),
                   "loopy BP: an appended factor's scope does not match the graph");
  FactorGraph& g = ownedGraph();
  domainsValid_ = false;  // the underflow check's arc-consistent domains cover the old graph only
  for (const Variable& v : vars) g.addVariable(v);
  for (const Factor& f : factors) g.addFactor(f);

  const bool keepRes = resValid_ && res_.size() == L_.numSlots() && cand_.size() == L_.numMessageEntries();
  if (!keepRes) resValid_ = false;
  // Holes up to half the live edges: the slots stay within 2.5 times the edges (spare
  // room is at most one more each), and a compaction is paid for by the moves before it.
  if (2 * L_.numHoles() > L_.numEdges()) relayout(n0, keepRes);
  else growInPlace(nf0, keepRes);

  const std::size_t n = L_.numVariables(), nf = L_.numFactors();
  table_.resize(L_.tableOff[nf], 0.0);
  logScale_.resize(nf, 0.0);
  psi_.resize(L_.psiOff[n], 0.0);
  psiLogScale_.resize(n, 0.0);
  prod_.resize(L_.psiOff[n], 0.0);
  for (std::size_t a = nf0; a < nf; ++a) loadFactor(a);
  fastVar_.resize(n, 0);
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
  // Only the variables of the new factors (and the new variables) can change fast status.
  for (std::uint32_t v : dirty_) {
    bool fv = L_.card[v] == 2;
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) fv = fv && fast_[e];
    fastVar_[v] = fv;
  }
  for (Work& w : work_) makeWork(w);
  marg_.resize(n);
  varTerm_.resize(n, 0.0);
  factorTerm_.resize(nf, 0.0);
}

void LoopyBP::growInPlace(std::size_t nf0, bool keepRes) {
  const std::vector<BPLayout::EdgeMove> moves = L_.append(graph());
  const std::size_t slots = L_.numSlots(), entries = L_.numMessageEntries();
  if (warm_) msg_.resize(entries, 0.0);
  if (keepRes) res_.resize(slots, 0.0), cand_.resize(entries, 0.0);
  pair_.resize(slots);
  fast_.resize(slots, 0);
  // A moved edge's old slot keeps its offset, so its values are copied across.
  for (const BPLayout::EdgeMove& m : moves) {
    const std::uint32_t c = L_.card[m.var];
    for (std::uint32_t k = 0; k < m.count; ++k) {
      const std::uint32_t from = m.from + k, to = m.to + k;
      const std::uint32_t fo = L_.msgOff[from], tOff = L_.msgOff[to];
      if (warm_) std::copy_n(&msg_[fo], c, &msg_[tOff]);
      if (keepRes) res_[to] = res_[from], std::copy_n(&cand_[fo], c, &cand_[tOff]);
      pair_[to] = pair_[from];
      fast_[to] = fast_[from], fast_[from] = 0;
    }
  }
  // The binary fast path of the moved edges' factors holds offsets that moved.
  for (const BPLayout::EdgeMove& m : moves)
    for (std::uint32_t e = m.to; e < m.to + m.count; ++e)
      if (fast_[e]) loadFactor(L_.edgeFactor[e]);
  // New edges start uniform (their residuals 0: their variables are marked changed).
  for (std::size_t a = nf0; a < L_.numFactors(); ++a)
    for (std::uint32_t q = L_.factorEdgeBegin[a]; q < L_.factorEdgeBegin[a + 1]; ++q) {
      const std::uint32_t e = L_.factorEdges[q], c = L_.card[L_.edgeVar[e]];
      if (warm_) std::fill_n(&msg_[L_.msgOff[e]], c, p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c);
      if (keepRes) res_[e] = 0.0;
    }
}

void LoopyBP::relayout(std::size_t n0, bool keepRes) {
  BPLayout old = std::move(L_);
  L_ = BPLayout(graph());
  const std::size_t n = L_.numVariables(), ne = L_.numSlots();
  // Edge arrays: an old variable's edges keep their order, the new factors' edges follow.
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
  // The binary fast path holds message offsets, which moved: reload those factors.
  for (std::size_t a = 0; a < old.numFactors(); ++a)
    if (L_.role[a] == FactorRole::Message && fast_[L_.factorEdges[L_.factorEdgeBegin[a]]]) loadFactor(a);
}

}  // namespace loci
