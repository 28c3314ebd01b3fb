// LoopyBP's results from converged (or stopped) messages: the variable and factor
// beliefs, and log Z as the Bethe approximation -F_Bethe (sum-product only); see the
// formula in loopy_bp.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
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
void LoopyBP::beliefs(InferenceResult& r) {
  const std::size_t n = L_.numVariables(), nf = L_.numFactors();
  const double* M = msg_.data();
  std::vector<double> b(L_.maxCard);
  double logZ = 0.0;
  r.marginals.resize(n);
  for (VarId v = 0; v < n; ++v) {
    const std::uint32_t c = L_.card[v];
    if (!cavity<Log>(v, kNoEdge, M, b.data()) || !normalise<Log>(b.data(), c))
      inconsistent("the belief of '" + g_.variable(v).name() + "' is zero");
    auto& m = r.marginals[v];
    m.resize(c);
    for (std::uint32_t s = 0; s < c; ++s) m[s] = toLinValue<Log>(b[s]);
    if constexpr (!Max) {
      const double* psi = &psi_[L_.psiOff[v]];
      double h = 0.0, u = 0.0;
      for (std::uint32_t s = 0; s < c; ++s) {
        if (m[s] <= 0.0) continue;
        h += m[s] * std::log(m[s]);
        u += m[s] * toLogValue<Log>(psi[s]);
      }
      logZ += u + psiLogScale_[v] + (static_cast<double>(L_.degree(v)) - 1.0) * h;
    }
  }
  if (p_.factorBeliefs) r.factorMarginals.resize(nf);
  std::vector<double> B(L_.maxTable);
  const std::size_t mc = L_.maxCard;
  for (std::size_t a = 0; a < nf; ++a) {
    const Factor& f = g_.factor(a);
    if (L_.role[a] == FactorRole::Constant) {
      logZ += logScale_[a];
      if (p_.factorBeliefs) r.factorMarginals[a] = Factor::scalar(1.0);
      continue;
    }
    if (L_.role[a] == FactorRole::Unary) {
      if (p_.factorBeliefs) {
        Factor& fm = r.factorMarginals[a];
        fm = f.space() == Space::Linear ? f : f.toLinear();  // same scope; the values are replaced
        fm.values() = r.marginals[f.vars()[0]];
      }
      continue;
    }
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
    // B = f * prod of cavities, in the working domain or (logArith) with logarithms.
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
      if (logArith) {
        const double mx = *std::max_element(B.begin(), B.begin() + size);
        if (mx == kNegInf) inconsistent("the belief of factor " + std::to_string(a) + " is zero");
        for (std::size_t idx = 0; idx < size; ++idx) B[idx] = std::exp(B[idx] - mx);
      }
      double t = 0.0;
      for (std::size_t idx = 0; idx < size; ++idx) t += B[idx];
      return t;
    };
    double total = fill(Log);
    if (!Log && !(total > kTiny)) total = fill(true);  // the linear product may have underflowed
    if (!(total > 0.0)) inconsistent("the belief of factor " + std::to_string(a) + " is zero");
    const double inv = 1.0 / total;
    double term = 0.0;
    for (std::size_t idx = 0; idx < size; ++idx) {
      const double q = B[idx] *= inv;
      if constexpr (!Max)
        if (q > 0.0) term += q * (toLogValue<Log>(T[idx]) - std::log(q));
    }
    logZ += term + logScale_[a];
    if (p_.factorBeliefs) {
      Factor& fm = r.factorMarginals[a];
      fm = f.space() == Space::Linear ? f : f.toLinear();  // same scope; the values are replaced
      std::copy(B.begin(), B.begin() + size, fm.values().begin());
    }
  }
  if constexpr (!Max) r.logZ = logZ;
}

template void LoopyBP::beliefs<false, false>(InferenceResult&);
template void LoopyBP::beliefs<false, true>(InferenceResult&);
template void LoopyBP::beliefs<true, false>(InferenceResult&);
template void LoopyBP::beliefs<true, true>(InferenceResult&);

}  // namespace loci
