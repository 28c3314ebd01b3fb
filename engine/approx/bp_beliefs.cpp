// LoopyBP's results from converged (or stopped) messages: the variable and factor
// beliefs, and log Z as the Bethe approximation -F_Bethe (sum-product only); see the
// formula in loopy_bp.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

using bp::kNegInf;
using bp::kNoEdge;
using bp::kTiny;
using bp::normalise;
using bp::toLinValue;
using bp::toLogValue;

template <bool Log, bool Max>
double LoopyBP::variableTerm(VarId v) {
  const std::uint32_t c = L_.card[v];
  std::vector<double>& m = marg_[v];
  m.resize(c);
  double* b = work_[0].out.data();
  if (!cavity<Log>(v, kNoEdge, msg_.data(), b) || !normalise<Log>(b, c))
    inconsistent("the belief of '" + graph().variable(v).name() + "' is zero");
  for (std::uint32_t s = 0; s < c; ++s) m[s] = toLinValue<Log>(b[s]);
  if constexpr (Max) return 0.0;
  const double* psi = &psi_[L_.psiOff[v]];
  double h = 0.0, u = 0.0;
  for (std::uint32_t s = 0; s < c; ++s) {
    if (m[s] <= 0.0) continue;
    h += m[s] * std::log(m[s]);
    u += m[s] * toLogValue<Log>(psi[s]);
  }
  return u + psiLogScale_[v] + (static_cast<double>(L_.degree(v)) - 1.0) * h;
}

template <bool Log, bool Max>
double LoopyBP::factorTerm(std::size_t a, std::vector<double>& B) {
  const Factor& f = graph().factor(a);
  if (L_.role[a] == FactorRole::Constant) return logScale_[a];
  if (L_.role[a] == FactorRole::Unary) return 0.0;  // folded into psi
  const double* M = msg_.data();
  const std::size_t mc = L_.maxCard;
  const std::uint32_t fb = L_.factorEdgeBegin[a], ar = L_.arity(a);
  double* cav = work_[0].cav.data();
  for (std::uint32_t p = 0; p < ar; ++p) {
    const std::uint32_t e = L_.factorEdges[fb + p];
    if (!cavity<Log>(L_.edgeVar[e], e, M, cav + p * mc))
      inconsistent("the belief of factor " + std::to_string(a) + " is zero");
    work_[0].states[p] = 0;
  }
  const double* T = &table_[L_.tableOff[a]];
  const std::size_t size = f.size();
  // B = f * prod of cavities, in the working domain or (logArith) with logarithms,
  // shifted by exp(-shift).
  double shift = 0.0;
  auto fill = [&](bool logArith) {
    for (std::size_t idx = 0; idx < size; ++idx) {
      double v = logArith ? toLogValue<Log>(T[idx]) : T[idx];
      for (std::uint32_t p = 0; p < ar; ++p) {
        const double c = cav[p * mc + work_[0].states[p]];
        v = logArith ? v + toLogValue<Log>(c) : v * c;
      }
      B[idx] = v;
      for (std::uint32_t p = 0; p < ar; ++p) {
        if (++work_[0].states[p] < f.cards()[p]) break;
        work_[0].states[p] = 0;
      }
    }
    shift = 0.0;
    if (logArith) {
      const double mx = *std::max_element(B.begin(), B.begin() + size);
      if (mx == kNegInf) inconsistent("the belief of factor " + std::to_string(a) + " is zero");
      for (std::size_t idx = 0; idx < size; ++idx) B[idx] = std::exp(B[idx] - mx);
      shift = mx;
    }
    double t = 0.0;
    for (std::size_t idx = 0; idx < size; ++idx) t += B[idx];
    return t;
  };
  double total = fill(Log);
  if (!Log && !(total > kTiny)) total = fill(true);  // the linear product may have underflowed
  if (!(total > 0.0)) inconsistent("the belief of factor " + std::to_string(a) + " is zero");
  const double inv = 1.0 / total;
  for (std::size_t idx = 0; idx < size; ++idx) B[idx] *= inv;
  if constexpr (Max) return logScale_[a];
  // sum_x b_a log(f_a / b_a) without a logarithm per entry: b_a = f_a prod_p cav_p / Z_a
  // (Z_a = total, times exp(shift) when B was shifted), so over the entries with b_a > 0
  // log(f_a / b_a) = log Z_a - sum_p log cav_p(x_p), and the term is
  //   log Z_a - sum_p sum_x b_p(x) log cav_p(x)
  // with b_p the belief's marginal on its p-th variable (b_p(x) > 0 implies cav_p(x) > 0).
  double* marg = work_[0].acc.data();
  double term = std::log(total) + shift;
  for (std::uint32_t p = 0; p < ar; ++p) {
    const std::uint32_t c = static_cast<std::uint32_t>(f.cards()[p]);
    std::fill(marg, marg + c, 0.0);
    std::size_t stride = 1;
    for (std::uint32_t r = 0; r < p; ++r) stride *= f.cards()[r];
    for (std::size_t idx = 0; idx < size;)  // the table index is x_p's stride times x_p, plus the rest
      for (std::uint32_t x = 0; x < c; ++x)
        for (std::size_t k = 0; k < stride; ++k) marg[x] += B[idx++];
    for (std::uint32_t x = 0; x < c; ++x)
      if (marg[x] > 0.0) term -= marg[x] * toLogValue<Log>(cav[p * mc + x]);
  }
  return term + logScale_[a];
}

template <bool Log, bool Max>
void LoopyBP::beliefs(InferenceResult& r) {
  const std::size_t n = L_.numVariables(), nf = L_.numFactors();
  // A local warm start recomputes only what the run reached: the variables it swept or
  // whose psi changed (touched_), and the factors holding one of them.
  const bool local = beliefStart_ && !p_.factorBeliefs && marg_.size() == n && factorTerm_.size() == nf;
  if (!local) {
    marg_.assign(n, {});
    varTerm_.assign(n, 0.0);
    factorTerm_.assign(nf, 0.0);
  }
  std::vector<double> B(L_.maxTable);
  std::vector<std::uint32_t> factors;  // local: the factors of the touched variables, each once
  std::vector<std::uint8_t> listed(local ? nf : 0, 0);
  for (VarId v = 0; v < n; ++v) {
    if (local && !touched_[v]) continue;
    varTerm_[v] = variableTerm<Log, Max>(v);
    if (!local) continue;
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e)
      if (!listed[L_.edgeFactor[e]]) listed[L_.edgeFactor[e]] = 1, factors.push_back(L_.edgeFactor[e]);
  }
  for (std::uint32_t a : factors) factorTerm_[a] = factorTerm<Log, Max>(a, B);
  if (p_.factorBeliefs) r.factorMarginals.resize(nf);
  for (std::size_t a = 0; a < nf && !local; ++a) {
    factorTerm_[a] = factorTerm<Log, Max>(a, B);
    if (!p_.factorBeliefs) continue;
    const Factor& f = graph().factor(a);
    Factor& fm = r.factorMarginals[a];
    if (L_.role[a] == FactorRole::Constant) {
      fm = Factor::scalar(1.0);
      continue;
    }
    fm = f.space() == Space::Linear ? f : f.toLinear();  // same scope; the values are replaced
    if (L_.role[a] == FactorRole::Unary) fm.values() = marg_[f.vars()[0]];
    else std::copy(B.begin(), B.begin() + f.size(), fm.values().begin());
  }
  // Kept for a local warm start only; otherwise handed over without a copy.
  if (localWarmStarts() && !p_.factorBeliefs) r.marginals = marg_;
  else r.marginals = std::move(marg_);
  if constexpr (!Max) {
    double logZ = 0.0;
    for (double t : varTerm_) logZ += t;
    for (double t : factorTerm_) logZ += t;
    r.logZ = logZ;
  }
}

template void LoopyBP::beliefs<false, false>(InferenceResult&);
template void LoopyBP::beliefs<false, true>(InferenceResult&);
template void LoopyBP::beliefs<true, false>(InferenceResult&);
template void LoopyBP::beliefs<true, true>(InferenceResult&);
template double LoopyBP::variableTerm<false, false>(VarId);
template double LoopyBP::variableTerm<false, true>(VarId);
template double LoopyBP::variableTerm<true, false>(VarId);
template double LoopyBP::variableTerm<true, true>(VarId);
template double LoopyBP::factorTerm<false, false>(std::size_t, std::vector<double>&);
template double LoopyBP::factorTerm<false, true>(std::size_t, std::vector<double>&);
template double LoopyBP::factorTerm<true, false>(std::size_t, std::vector<double>&);
template double LoopyBP::factorTerm<true, true>(std::size_t, std::vector<double>&);

}  // namespace loci
