// Internal to LoopyBP, not a public header: the message-update kernels (linear and log
// domain) that every schedule runs, and the working-domain helpers they share.
//
// Included by the units of loopy BP (loopy_bp.cpp, bp_schedule_*.cpp, bp_beliefs.cpp,
// bp_map_decoding.cpp) so that the schedules' inner loops inline the kernels. The
// equations they implement are documented in loopy_bp.h.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "engine/approx/loopy_bp.h"

namespace loci {

namespace bp {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-200;  // linear products below this are rescaled
constexpr std::uint32_t kNoEdge = std::numeric_limits<std::uint32_t>::max();

// Log, and linear value, of a working-domain value.
template <bool Log> double toLogValue(double x) {
  if constexpr (Log) return x;
  else return x > 0.0 ? std::log(x) : kNegInf;
}
template <bool Log> double toLinValue(double x) {
  if constexpr (Log) return std::exp(x);
  else return x;
}

// Normalises a working-domain vector to sum 1 (log: log-sum-exp 0); false when all zero.
template <bool Log> bool normalise(double* v, std::uint32_t c) {
  if constexpr (Log) {
    double mx = kNegInf;
    for (std::uint32_t s = 0; s < c; ++s) mx = std::max(mx, v[s]);
    if (mx == kNegInf) return false;
    double acc = 0.0;
    for (std::uint32_t s = 0; s < c; ++s) acc += std::exp(v[s] - mx);
    const double lse = mx + std::log(acc);
    for (std::uint32_t s = 0; s < c; ++s) v[s] -= lse;
  } else {
    double sum = 0.0;
    for (std::uint32_t s = 0; s < c; ++s) sum += v[s];
    if (!(sum > 0.0)) return false;
    const double inv = 1.0 / sum;
    for (std::uint32_t s = 0; s < c; ++s) v[s] *= inv;
  }
  return true;
}

// The linear message of a pairwise factor of any cardinalities: out(x) = SUM_y f c(y),
// with f = T[x + c0 * y] into position 0 and T[y + c0 * x] into position 1 (the table
// index is x0 + c0 * x1), c the other side's cavity. A dense matrix-vector product
// without the odometer; each entry is summed in the odometer's order, so the result is
// the same. out must be zero on entry; returns the sum of its entries.
template <bool Max>
inline double pairwiseProduct(const double* T, std::uint32_t into, std::uint32_t c0, std::uint32_t c1, const double* c,
                              double* out) {
  if (into == 0) {
    for (std::uint32_t y = 0; y < c1; ++y) {
      const double cy = c[y];
      const double* row = T + static_cast<std::size_t>(c0) * y;
      for (std::uint32_t x = 0; x < c0; ++x) {
        if constexpr (Max) out[x] = std::max(out[x], row[x] * cy);
        else out[x] += row[x] * cy;
      }
    }
  } else {
    for (std::uint32_t x = 0; x < c1; ++x) {
      const double* row = T + static_cast<std::size_t>(c0) * x;
      double acc = 0.0;
      for (std::uint32_t y = 0; y < c0; ++y) {
        if constexpr (Max) acc = std::max(acc, row[y] * c[y]);
        else acc += row[y] * c[y];
      }
      out[x] = acc;
    }
  }
  double total = 0.0;
  for (std::uint32_t x = 0; x < (into == 0 ? c0 : c1); ++x) total += out[x];
  return total;
}

}  // namespace bp

template <bool Log>
bool LoopyBP::cavity(std::uint32_t j, std::uint32_t exclude, const double* M, double* out) const {
  const std::uint32_t c = L_.card[j];
  const double* p = &psi_[L_.psiOff[j]];
  std::copy(p, p + c, out);
  for (std::uint32_t e = L_.varEdgeBegin[j]; e < L_.varEdgeEnd[j]; ++e) {
    if (e == exclude) continue;
    const double* m = M + L_.msgOff[e];
    if constexpr (Log) {
      for (std::uint32_t s = 0; s < c; ++s) out[s] += m[s];
    } else {
      double mx = 0.0;
      for (std::uint32_t s = 0; s < c; ++s) mx = std::max(mx, out[s] *= m[s]);
      if (mx < bp::kTiny) {
        if (mx == 0.0) return false;
        const double inv = 1.0 / mx;
        for (std::uint32_t s = 0; s < c; ++s) out[s] *= inv;
      }
    }
  }
  if constexpr (Log) return *std::max_element(out, out + c) > bp::kNegInf;
  else return true;
}

// Generic message for any arity and cardinality, with explicit (rescaled) cavities. In
// linear mode a result near underflow is recomputed with log arithmetic. False when
// the message is zero.
template <bool Log, bool Max>
bool LoopyBP::computeGeneric(std::uint32_t e, const double* M, double* out, Work& w) const {
  const std::uint32_t a = L_.edgeFactor[e], k = L_.edgePos[e], fb = L_.factorEdgeBegin[a], ar = L_.arity(a);
  const std::size_t mc = L_.maxCard;
  const double* T = &table_[L_.tableOff[a]];
  const std::size_t size = L_.tableOff[a + 1] - L_.tableOff[a];
  double* cav = w.cav.data();
  std::uint32_t* st = w.states.data();
  for (std::uint32_t p = 0; p < ar; ++p) {
    st[p] = 0;
    if (p == k) continue;
    const std::uint32_t e2 = L_.factorEdges[fb + p];
    if (!cavity<Log>(L_.edgeVar[e2], e2, M, cav + p * mc)) return false;
  }
  const std::uint32_t ci = L_.card[L_.edgeVar[e]];
  auto cardAt = [&](std::uint32_t p) { return L_.card[L_.edgeVar[L_.factorEdges[fb + p]]]; };
  auto advance = [&]() {
    for (std::uint32_t p = 0; p < ar; ++p) {
      if (++st[p] < cardAt(p)) return;
      st[p] = 0;
    }
  };
  auto logSum = [&](auto&& logTerm) {  // out[x] = log sum exp, or max, of logTerm over the table
    double* acc = w.acc.data();
    std::fill(out, out + ci, bp::kNegInf);
    std::fill(acc, acc + ci, 0.0);
    for (std::size_t idx = 0; idx < size; ++idx, advance()) {
      const double v = logTerm(idx);
      if (v == bp::kNegInf) continue;
      double& m = out[st[k]];
      if constexpr (Max) {
        m = std::max(m, v);
      } else if (v > m) {
        acc[st[k]] = acc[st[k]] * std::exp(m - v) + 1.0;
        m = v;
      } else {
        acc[st[k]] += std::exp(v - m);
      }
    }
    if constexpr (!Max)
      for (std::uint32_t s = 0; s < ci; ++s)
        if (out[s] != bp::kNegInf) out[s] += std::log(acc[s]);
  };
  if constexpr (Log) {
    logSum([&](std::size_t idx) {
      double v = T[idx];
      if (v == bp::kNegInf) return v;
      for (std::uint32_t p = 0; p < ar; ++p)
        if (p != k) v += cav[p * mc + st[p]];
      return v;
    });
    return true;
  } else {
    std::fill(out, out + ci, 0.0);
    double total = 0.0;
    if (ar == 2) {
      total = bp::pairwiseProduct<Max>(T, k, cardAt(0), cardAt(1), cav + (1 - k) * mc, out);
    } else {
      for (std::size_t idx = 0; idx < size; ++idx, advance()) {
        double v = T[idx];
        if (v == 0.0) continue;
        for (std::uint32_t p = 0; p < ar; ++p)
          if (p != k) v *= cav[p * mc + st[p]];
        if constexpr (Max) out[st[k]] = std::max(out[st[k]], v);
        else out[st[k]] += v;
        total += v;
      }
    }
    if (total > bp::kTiny) return true;
    // Products this small may have underflowed: redo them with log arithmetic.
    for (std::uint32_t p = 0; p < ar; ++p) st[p] = 0;
    logSum([&](std::size_t idx) {
      double v = bp::toLogValue<false>(T[idx]);
      if (v == bp::kNegInf) return v;
      for (std::uint32_t p = 0; p < ar; ++p)
        if (p != k) v += bp::toLogValue<false>(cav[p * mc + st[p]]);
      return v;
    });
    const double mx = *std::max_element(out, out + ci);
    if (mx == bp::kNegInf) return false;
    for (std::uint32_t s = 0; s < ci; ++s) out[s] = std::exp(out[s] - mx);
    return true;
  }
}

template <bool Log>
inline void LoopyBP::refreshProd(std::uint32_t v, const double* M, double* P) const {
  const std::uint32_t c = L_.card[v], off = L_.psiOff[v];
  double* p = P + off;
  const double* psi = &psi_[off];
  std::copy(psi, psi + c, p);
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
    const double* m = M + L_.msgOff[e];
    for (std::uint32_t s = 0; s < c; ++s) p[s] = Log ? p[s] + m[s] : p[s] * m[s];
  }
}

// Normalises and damps out (working domain) against old; returns the change.
template <bool Log>
inline double LoopyBP::finish(std::uint32_t e, double* out, const double* old) const {
  const std::uint32_t c = L_.card[L_.edgeVar[e]];
  if (!bp::normalise<Log>(out, c)) inconsistent("the message to '" + graph().variable(L_.edgeVar[e]).name() + "' is zero");
  if (p_.damping > 0.0)
    for (std::uint32_t s = 0; s < c; ++s) out[s] = damp<Log>(out[s], old[s]);
  double diff = 0.0;
  for (std::uint32_t s = 0; s < c; ++s) diff = std::max(diff, std::abs(bp::toLinValue<Log>(out[s]) - bp::toLinValue<Log>(old[s])));
  return diff;
}

// One entry of the damped message (1 - d) * fresh + d * old; both normalised, so the
// result is too. Linear: one multiply-add; log domain: one log-sum-exp.
template <bool Log>
[[gnu::always_inline]] inline double LoopyBP::damp(double fresh, double old) const {
  if constexpr (Log) return logAdd(logKeep_ + fresh, logDamp_ + old);
  else return fresh + p_.damping * (old - fresh);
}

namespace bp {

// Binary pairwise message in registers, undamped: out(x) ∝ SUM_y t[2x + y] c(y) with the
// cavity c ∝ (p0 m1, p1 m0) (linear; log: p - m), where p is the sender's belief product
// and m the message it received from this factor (P / m without a division). A zero m0
// makes p0 = 0 too, so both entries vanish and the sum test sends it to the careful
// path. False when the careful path is needed (a tiny or zero product).
template <bool Log, bool Max>
[[gnu::always_inline]] inline bool pairKernel(const double* t, double p0, double p1, double m0, double m1, double& o0,
                                              double& o1) {
  double c0, c1;
  if constexpr (Log) {
    if (m0 == kNegInf || m1 == kNegInf) return false;
    c0 = p0 - m0;
    c1 = p1 - m1;
  } else {
    c0 = p0 * m1;
    c1 = p1 * m0;
  }
  if constexpr (Log) {
    if constexpr (Max) {
      o0 = std::max(t[0] + c0, t[1] + c1);
      o1 = std::max(t[2] + c0, t[3] + c1);
    } else {
      o0 = logAdd(t[0] + c0, t[1] + c1);
      o1 = logAdd(t[2] + c0, t[3] + c1);
    }
    const double lse = logAdd(o0, o1);
    if (lse == kNegInf) return false;
    o0 -= lse;
    o1 -= lse;
  } else {
    if constexpr (Max) {
      o0 = std::max(t[0] * c0, t[1] * c1);
      o1 = std::max(t[2] * c0, t[3] * c1);
    } else {
      o0 = t[0] * c0 + t[1] * c1;
      o1 = t[2] * c0 + t[3] * c1;
    }
    const double sum = o0 + o1;
    if (!(sum > kTiny)) return false;  // zero, or small enough to need rescaling
    const double inv = 1.0 / sum;
    o0 *= inv;
    o1 *= inv;
  }
  return true;
}

}  // namespace bp

// Binary pairwise message into i from j (see bp::pairKernel).
template <bool Log, bool Max>
[[gnu::always_inline]] inline bool LoopyBP::pairMessage(const PairEdge& pe, const double* M, const double* P,
                                                        double& o0, double& o1) const {
  return bp::pairKernel<Log, Max>(pe.t, P[pe.prodJ], P[pe.prodJ + 1], M[pe.rev], M[pe.rev + 1], o0, o1);
}

template <bool Log, bool Max>
inline double LoopyBP::update(std::uint32_t e, const double* M, const double* P, double* dst, const double* old,
                              Work& w) const {
  double o0, o1;
  if (fast_[e] && pairMessage<Log, Max>(pair_[e], M, P, o0, o1)) {
    if (p_.damping > 0.0) {
      o0 = damp<Log>(o0, old[0]);
      o1 = damp<Log>(o1, old[1]);
    }
    const double diff = std::max(std::abs(bp::toLinValue<Log>(o0) - bp::toLinValue<Log>(old[0])),
                                 std::abs(bp::toLinValue<Log>(o1) - bp::toLinValue<Log>(old[1])));
    dst[0] = o0;
    dst[1] = o1;
    return diff;
  }
  return updateGeneric<Log, Max>(e, M, dst, old, w);
}

// Updates every message into v from (Min, Pin), writing (Mout, Pout); in place for the
// sequential schedules. Returns the largest change.
template <bool Log, bool Max>
inline double LoopyBP::sweepVariable(std::uint32_t v, const double* Min, const double* Pin, double* Mout, double* Pout,
                                     Work& w) const {
  const std::uint32_t eb = L_.varEdgeBegin[v], ee = L_.varEdgeEnd[v], po = L_.psiOff[v];
  double md = 0.0;
  if (fastVar_[v]) {
    // Binary variable with binary pairwise factors only: its new belief product is
    // accumulated on the way. What the loop reads is held in locals, so that neither the
    // stores into Mout nor the call of the careful path make the compiler reload it.
    const bool damped = p_.damping > 0.0;
    const PairEdge* pair = pair_.data();
    const std::uint32_t* msgOff = L_.msgOff.data();
    double q0 = psi_[po], q1 = psi_[po + 1];
    for (std::uint32_t e = eb; e < ee; ++e) {
      const std::uint32_t off = msgOff[e];
      const double* old = Min + off;
      double* dst = Mout + off;
      const PairEdge& pe = pair[e];
      const double* pj = Pin + pe.prodJ;
      const double* mj = Min + pe.rev;
      double o0, o1;
      if (bp::pairKernel<Log, Max>(pe.t, pj[0], pj[1], mj[0], mj[1], o0, o1)) {
        const double old0 = old[0], old1 = old[1];
        if (damped) {
          o0 = damp<Log>(o0, old0);
          o1 = damp<Log>(o1, old1);
        }
        // Both messages sum to 1, so their two entries change by the same amount.
        md = std::max(md, std::abs(bp::toLinValue<Log>(o0) - bp::toLinValue<Log>(old0)));
        dst[0] = o0;
        dst[1] = o1;
      } else {
        md = std::max(md, updateGeneric<Log, Max>(e, Min, dst, old, w));
        o0 = dst[0];
        o1 = dst[1];
      }
      if constexpr (Log) {
        q0 += o0;
        q1 += o1;
      } else {
        q0 *= o0;
        q1 *= o1;
      }
    }
    Pout[po] = q0;
    Pout[po + 1] = q1;
    return md;
  }
  for (std::uint32_t e = eb; e < ee; ++e)
    md = std::max(md, update<Log, Max>(e, Min, Pin, Mout + L_.msgOff[e], Min + L_.msgOff[e], w));
  refreshProd<Log>(v, Mout, Pout);
  return md;
}

template <bool Log, bool Max>
[[gnu::noinline]] double LoopyBP::updateGeneric(std::uint32_t e, const double* M, double* dst, const double* old,
                                                Work& w) const {
  double* out = w.out.data();
  if (!computeGeneric<Log, Max>(e, M, out, w))
    inconsistent("the message to '" + graph().variable(L_.edgeVar[e]).name() + "' is zero");
  const double diff = finish<Log>(e, out, old);
  std::copy(out, out + L_.card[L_.edgeVar[e]], dst);
  return diff;
}

}  // namespace loci
