#include "engine/approx/loopy_bp.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <utility>

#include "engine/base/error.h"
#include "engine/approx/indexed_max_heap.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-200;  // linear products below this are rescaled
constexpr std::uint32_t kNoEdge = std::numeric_limits<std::uint32_t>::max();

// Log of a working-domain value.
template <bool Log> double toLogValue(double x) {
  if constexpr (Log) return x;
  else return x > 0.0 ? std::log(x) : kNegInf;
}
template <bool Log> double toLinValue(double x) {
  if constexpr (Log) return std::exp(x);
  else return x;
}
template <bool Log> constexpr double zeroValue() {
  if constexpr (Log) return kNegInf;
  else return 0.0;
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

}  // namespace

std::string toString(BPSchedule s) {
  switch (s) {
    case BPSchedule::Parallel: return "parallel";
    case BPSchedule::Sequential: return "sequential";
    case BPSchedule::Random: return "random";
    case BPSchedule::Residual: return "residual";
  }
  return "unknown";
}

std::optional<BPSchedule> parseBPSchedule(const std::string& name) {
  for (BPSchedule s : {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random, BPSchedule::Residual})
    if (toString(s) == name) return s;
  return std::nullopt;
}

LoopyBP::LoopyBP(FactorGraph g, Params p) : LoopyBP(std::move(g), Evidence{}, p) {}

LoopyBP::LoopyBP(FactorGraph g, const Evidence& e, Params p)
    : g_(std::move(g)), e_(e), p_(p), L_(g_), rng_(p.seed) {
  e_.validate(g_);
  setParams(p);
  const std::size_t n = L_.numVariables(), nf = L_.numFactors(), ne = L_.numEdges();
  scratch_.assign(std::max<std::size_t>(1, L_.maxArity) * L_.maxCard, 0.0);
  out_.assign(L_.maxCard, 0.0);
  acc_.assign(L_.maxCard, 0.0);
  states_.assign(std::max<std::size_t>(1, L_.maxArity), 0);
  table_.assign(L_.tableOff[nf], 0.0);
  logScale_.assign(nf, 0.0);
  psi_.assign(L_.psiOff[n], 0.0);
  psiLogScale_.assign(n, 0.0);
  pair_.resize(ne);
  fast_.assign(ne, 0);
  order_.resize(n);
  for (std::uint32_t v = 0; v < n; ++v) order_[v] = v;
  loadAll();
  fastVar_.assign(n, 0);
  for (std::uint32_t v = 0; v < n; ++v) {
    bool fast = L_.card[v] == 2;
    for (std::uint32_t k = L_.varEdgeBegin[v]; k < L_.varEdgeBegin[v + 1]; ++k) fast = fast && fast_[k];
    fastVar_[v] = fast;
  }
}

void LoopyBP::setParams(const Params& p) {
  LOCI_REQUIRE(p.damping >= 0.0 && p.damping < 1.0, "loopy BP: damping must be in [0, 1)");
  LOCI_REQUIRE(p.tolerance >= 0.0, "loopy BP: tolerance must be >= 0");
  LOCI_REQUIRE(!(p.maxSeconds < 0.0) && !std::isnan(p.maxSeconds), "loopy BP: time limit must be >= 0");
  const bool convert = warm_ && p.logDomain != p_.logDomain;
  if (convert)
    for (double& m : msg_) m = p.logDomain ? (m > 0.0 ? std::log(m) : kNegInf) : std::exp(m);
  const bool reload = p.logDomain != p_.logDomain;
  p_ = p;
  rng_.seed(p.seed);
  if (reload && !(logScale_.empty() && psiLogScale_.empty())) loadAll();  // not during construction
}

void LoopyBP::setFactor(std::size_t i, Factor f) {
  g_.setFactor(i, std::move(f));
  loadFactor(i);
  if (L_.role[i] == FactorRole::Unary) loadPsi(g_.factor(i).vars()[0]);
}

void LoopyBP::setEvidence(const Evidence& e) {
  e.validate(g_);
  e_ = e;
  for (VarId v = 0; v < L_.numVariables(); ++v) loadPsi(v);
}

void LoopyBP::reset() { warm_ = false; }

void LoopyBP::loadAll() {
  for (std::size_t a = 0; a < L_.numFactors(); ++a) loadFactor(a);
  for (VarId v = 0; v < L_.numVariables(); ++v) loadPsi(v);
}

void LoopyBP::loadFactor(std::size_t a) {
  const Factor& f = g_.factor(a);
  const bool fLog = f.space() == Space::Log;
  if (L_.role[a] == FactorRole::Constant) {
    logScale_[a] = fLog ? f[0] : (f[0] > 0.0 ? std::log(f[0]) : kNegInf);
    return;
  }
  const double mx = f.maxValue();
  const double lmx = fLog ? mx : (mx > 0.0 ? std::log(mx) : kNegInf);
  logScale_[a] = lmx;
  double* t = &table_[L_.tableOff[a]];
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double v = f[i];
    if (lmx == kNegInf) t[i] = p_.logDomain ? kNegInf : 0.0;
    else if (p_.logDomain) t[i] = fLog ? v - lmx : (v > 0.0 ? std::log(v / mx) : kNegInf);
    else t[i] = fLog ? std::exp(v - lmx) : v / mx;
  }
  if (L_.role[a] != FactorRole::Message) return;
  const std::uint32_t fb = L_.factorEdgeBegin[a];
  if (f.arity() == 2 && f.cards()[0] == 2 && f.cards()[1] == 2) {
    const std::uint32_t e0 = L_.factorEdges[fb], e1 = L_.factorEdges[fb + 1];
    auto fill = [&](std::uint32_t e, std::uint32_t rev, std::uint32_t j, bool first) {
      PairEdge& pe = pair_[e];
      // t[2 * x_i + x_j]; the table index is x0 + 2 * x1.
      if (first) {
        pe.t[0] = t[0], pe.t[1] = t[2], pe.t[2] = t[1], pe.t[3] = t[3];
      } else {
        pe.t[0] = t[0], pe.t[1] = t[1], pe.t[2] = t[2], pe.t[3] = t[3];
      }
      pe.rev = L_.msgOff[rev];
      pe.prodJ = L_.psiOff[j];
      fast_[e] = 1;
    };
    fill(e0, e1, L_.edgeVar[e1], true);
    fill(e1, e0, L_.edgeVar[e0], false);
  }
}

void LoopyBP::loadPsi(VarId v) {
  const std::uint32_t c = L_.card[v];
  double* p = &psi_[L_.psiOff[v]];
  const bool log = p_.logDomain;
  std::fill(p, p + c, log ? 0.0 : 1.0);
  double scale = 0.0;
  auto rescale = [&]() {  // keep the largest entry at 1 (log: 0)
    double mx = log ? kNegInf : 0.0;
    for (std::uint32_t s = 0; s < c; ++s) mx = std::max(mx, p[s]);
    if (log ? mx == kNegInf : mx == 0.0) {
      scale = kNegInf;
      return;
    }
    for (std::uint32_t s = 0; s < c; ++s) p[s] = log ? p[s] - mx : p[s] / mx;
    scale += log ? mx : std::log(mx);
  };
  for (std::uint32_t k = L_.unaryBegin[v]; k < L_.unaryBegin[v + 1]; ++k) {
    const std::uint32_t u = L_.unaryFactors[k];
    const double* t = &table_[L_.tableOff[u]];
    for (std::uint32_t s = 0; s < c; ++s) p[s] = log ? p[s] + t[s] : p[s] * t[s];
    scale += logScale_[u];
    rescale();
  }
  if (auto it = e_.soft().find(v); it != e_.soft().end()) {
    for (std::uint32_t s = 0; s < c; ++s) {
      const double w = it->second[s];
      p[s] = log ? p[s] + (w > 0.0 ? std::log(w) : kNegInf) : p[s] * w;
    }
    rescale();
  }
  if (auto it = e_.hard().find(v); it != e_.hard().end()) {
    for (std::uint32_t s = 0; s < c; ++s)
      if (s != it->second) p[s] = log ? kNegInf : 0.0;
    rescale();
  }
  if (scale == kNegInf) std::fill(p, p + c, log ? kNegInf : 0.0);
  psiLogScale_[v] = scale;
}

void LoopyBP::initMessages() {
  msg_.resize(L_.numMessageEntries());
  for (std::size_t e = 0; e < L_.numEdges(); ++e) {
    const std::uint32_t c = L_.card[L_.edgeVar[e]];
    const double u = p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c;
    std::fill(&msg_[L_.msgOff[e]], &msg_[L_.msgOff[e]] + c, u);
  }
  warm_ = true;
}

void LoopyBP::resetZeroMessages() {
  const double zero = p_.logDomain ? kNegInf : 0.0;
  for (std::size_t e = 0; e < L_.numEdges(); ++e) {
    const std::uint32_t c = L_.card[L_.edgeVar[e]];
    double* m = &msg_[L_.msgOff[e]];
    if (std::find(m, m + c, zero) == m + c) continue;
    const double u = p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c;
    std::fill(m, m + c, u);
  }
}

void LoopyBP::inconsistent(const std::string& where) const {
  throw InconsistentEvidence("loopy BP: " + where + ": " + zeroProbabilityReason(g_, e_));
}

std::vector<double> LoopyBP::message(std::size_t a, VarId v) const {
  LOCI_REQUIRE(v < L_.numVariables(), "loopy BP: no variable " + std::to_string(v));
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
    if (L_.edgeFactor[e] != a) continue;
    const std::uint32_t c = L_.card[v];
    std::vector<double> m(c, 1.0 / c);
    if (warm_)
      for (std::uint32_t s = 0; s < c; ++s)
        m[s] = p_.logDomain ? std::exp(msg_[L_.msgOff[e] + s]) : msg_[L_.msgOff[e] + s];
    return m;
  }
  throw InvalidArgument("loopy BP: factor " + std::to_string(a) + " sends no message to variable " +
                        std::to_string(v));
}

void LoopyBP::setMessage(std::size_t a, VarId v, const std::vector<double>& m) {
  LOCI_REQUIRE(v < L_.numVariables(), "loopy BP: no variable " + std::to_string(v));
  const std::uint32_t c = L_.card[v];
  LOCI_REQUIRE(m.size() == c, "loopy BP: seeded message has the wrong length");
  double sum = 0.0;
  for (double x : m) {
    LOCI_REQUIRE(x >= 0.0 && std::isfinite(x), "loopy BP: seeded message entries must be finite and >= 0");
    sum += x;
  }
  LOCI_REQUIRE(sum > 0.0, "loopy BP: seeded message is all zero");
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
    if (L_.edgeFactor[e] != a) continue;
    if (!warm_) initMessages();
    double* dst = &msg_[L_.msgOff[e]];
    for (std::uint32_t s = 0; s < c; ++s) {
      const double x = m[s] / sum;
      dst[s] = p_.logDomain ? (x > 0.0 ? std::log(x) : kNegInf) : x;
    }
    return;
  }
  throw InvalidArgument("loopy BP: factor " + std::to_string(a) + " sends no message to variable " +
                        std::to_string(v));
}

void LoopyBP::print(std::ostream& os) const {
  os << "LoopyBP: " << (p_.semiring == BPSemiring::SumProduct ? "sum" : "max") << "-product, "
     << toString(p_.schedule) << " schedule, " << (p_.logDomain ? "log" : "linear") << " domain, damping "
     << p_.damping << ", tolerance " << p_.tolerance << ", " << (warm_ ? "warm" : "cold") << "\n  ";
  L_.print(os);
}

// ---------------------------------------------------------------------------------
// Kernels.

template <bool Log>
bool LoopyBP::cavity(std::uint32_t j, std::uint32_t exclude, const double* M, double* out) const {
  const std::uint32_t c = L_.card[j];
  const double* p = &psi_[L_.psiOff[j]];
  std::copy(p, p + c, out);
  for (std::uint32_t e = L_.varEdgeBegin[j]; e < L_.varEdgeBegin[j + 1]; ++e) {
    if (e == exclude) continue;
    const double* m = M + L_.msgOff[e];
    if constexpr (Log) {
      for (std::uint32_t s = 0; s < c; ++s) out[s] += m[s];
    } else {
      double mx = 0.0;
      for (std::uint32_t s = 0; s < c; ++s) mx = std::max(mx, out[s] *= m[s]);
      if (mx < kTiny) {
        if (mx == 0.0) return false;
        const double inv = 1.0 / mx;
        for (std::uint32_t s = 0; s < c; ++s) out[s] *= inv;
      }
    }
  }
  if constexpr (Log) return *std::max_element(out, out + c) > kNegInf;
  else return true;
}

// Generic message for any arity and cardinality, with explicit (rescaled) cavities. In
// linear mode a result near underflow is recomputed with log arithmetic. False when
// the message is zero.
template <bool Log, bool Max>
bool LoopyBP::computeGeneric(std::uint32_t e, const double* M, double* out) {
  const std::uint32_t a = L_.edgeFactor[e], k = L_.edgePos[e], fb = L_.factorEdgeBegin[a], ar = L_.arity(a);
  const std::size_t mc = L_.maxCard;
  const double* T = &table_[L_.tableOff[a]];
  const std::size_t size = L_.tableOff[a + 1] - L_.tableOff[a];
  double* cav = scratch_.data();
  std::uint32_t* st = states_.data();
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
    double* acc = acc_.data();
    std::fill(out, out + ci, kNegInf);
    std::fill(acc, acc + ci, 0.0);
    for (std::size_t idx = 0; idx < size; ++idx, advance()) {
      const double v = logTerm(idx);
      if (v == kNegInf) continue;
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
        if (out[s] != kNegInf) out[s] += std::log(acc[s]);
  };
  if constexpr (Log) {
    logSum([&](std::size_t idx) {
      double v = T[idx];
      if (v == kNegInf) return v;
      for (std::uint32_t p = 0; p < ar; ++p)
        if (p != k) v += cav[p * mc + st[p]];
      return v;
    });
    return true;
  } else {
    std::fill(out, out + ci, 0.0);
    double total = 0.0;
    for (std::size_t idx = 0; idx < size; ++idx, advance()) {
      double v = T[idx];
      if (v == 0.0) continue;
      for (std::uint32_t p = 0; p < ar; ++p)
        if (p != k) v *= cav[p * mc + st[p]];
      if constexpr (Max) out[st[k]] = std::max(out[st[k]], v);
      else out[st[k]] += v;
      total += v;
    }
    if (total > kTiny) return true;
    // Products this small may have underflowed: redo them with log arithmetic.
    for (std::uint32_t p = 0; p < ar; ++p) st[p] = 0;
    logSum([&](std::size_t idx) {
      double v = toLogValue<false>(T[idx]);
      if (v == kNegInf) return v;
      for (std::uint32_t p = 0; p < ar; ++p)
        if (p != k) v += toLogValue<false>(cav[p * mc + st[p]]);
      return v;
    });
    const double mx = *std::max_element(out, out + ci);
    if (mx == kNegInf) return false;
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
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
    const double* m = M + L_.msgOff[e];
    for (std::uint32_t s = 0; s < c; ++s) p[s] = Log ? p[s] + m[s] : p[s] * m[s];
  }
}

// Normalises and damps out (working domain) against old; returns the change.
template <bool Log>
inline double LoopyBP::finish(std::uint32_t e, double* out, const double* old) {
  const std::uint32_t c = L_.card[L_.edgeVar[e]];
  if (!normalise<Log>(out, c)) inconsistent("the message to '" + g_.variable(L_.edgeVar[e]).name() + "' is zero");
  if (p_.damping > 0.0) {
    const double d = p_.damping;
    for (std::uint32_t s = 0; s < c; ++s) {
      if constexpr (Log) out[s] = (out[s] == kNegInf || old[s] == kNegInf) ? kNegInf : d * old[s] + (1 - d) * out[s];
      else out[s] = std::pow(old[s], d) * std::pow(out[s], 1 - d);
    }
    if (!normalise<Log>(out, c))
      inconsistent("the damped message to '" + g_.variable(L_.edgeVar[e]).name() + "' is zero");
  }
  double diff = 0.0;
  for (std::uint32_t s = 0; s < c; ++s) diff = std::max(diff, std::abs(toLinValue<Log>(out[s]) - toLinValue<Log>(old[s])));
  return diff;
}

// Binary pairwise message into i from j, undamped, in registers. False when the
// careful path is needed (a tiny or zero product).
template <bool Log, bool Max>
[[gnu::always_inline]] inline bool LoopyBP::pairMessage(const PairEdge& pe, const double* M, const double* P,
                                                        double& o0, double& o1) const {
  // Cavity of j: its belief product without this factor's message m = (m0, m1). In
  // linear space P / m ∝ (P0 * m1, P1 * m0), with no division. A zero m0 makes P0 = 0
  // too, so both entries vanish and the sum test below sends it to the careful path.
  const double p0 = P[pe.prodJ], p1 = P[pe.prodJ + 1], m0 = M[pe.rev], m1 = M[pe.rev + 1];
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
      o0 = std::max(pe.t[0] + c0, pe.t[1] + c1);
      o1 = std::max(pe.t[2] + c0, pe.t[3] + c1);
    } else {
      o0 = logAdd(pe.t[0] + c0, pe.t[1] + c1);
      o1 = logAdd(pe.t[2] + c0, pe.t[3] + c1);
    }
    const double lse = logAdd(o0, o1);
    if (lse == kNegInf) return false;
    o0 -= lse;
    o1 -= lse;
  } else {
    if constexpr (Max) {
      o0 = std::max(pe.t[0] * c0, pe.t[1] * c1);
      o1 = std::max(pe.t[2] * c0, pe.t[3] * c1);
    } else {
      o0 = pe.t[0] * c0 + pe.t[1] * c1;
      o1 = pe.t[2] * c0 + pe.t[3] * c1;
    }
    const double sum = o0 + o1;
    if (!(sum > kTiny)) return false;  // zero, or small enough to need rescaling
    const double inv = 1.0 / sum;
    o0 *= inv;
    o1 *= inv;
  }
  return true;
}

template <bool Log, bool Max>
inline double LoopyBP::update(std::uint32_t e, const double* M, const double* P, double* dst, const double* old) {
  double o0, o1;
  if (fast_[e] && p_.damping == 0.0 && pairMessage<Log, Max>(pair_[e], M, P, o0, o1)) {
    const double diff = std::max(std::abs(toLinValue<Log>(o0) - toLinValue<Log>(old[0])),
                                 std::abs(toLinValue<Log>(o1) - toLinValue<Log>(old[1])));
    dst[0] = o0;
    dst[1] = o1;
    return diff;
  }
  return updateGeneric<Log, Max>(e, M, dst, old);
}

// Updates every message into v from (Min, Pin), writing (Mout, Pout); in place for the
// sequential schedules. Returns the largest change.
template <bool Log, bool Max>
inline double LoopyBP::sweepVariable(std::uint32_t v, const double* Min, const double* Pin, double* Mout, double* Pout) {
  const std::uint32_t eb = L_.varEdgeBegin[v], ee = L_.varEdgeBegin[v + 1], po = L_.psiOff[v];
  double md = 0.0;
  if (fastVar_[v] && p_.damping == 0.0) {
    // Binary variable with binary pairwise factors only: its new belief product is
    // accumulated on the way.
    double q0 = psi_[po], q1 = psi_[po + 1];
    for (std::uint32_t e = eb; e < ee; ++e) {
      const std::uint32_t off = L_.msgOff[e];
      double o0, o1;
      if (pairMessage<Log, Max>(pair_[e], Min, Pin, o0, o1)) {
        // Both messages sum to 1, so their two entries change by the same amount.
        md = std::max(md, std::abs(toLinValue<Log>(o0) - toLinValue<Log>(Min[off])));
        Mout[off] = o0;
        Mout[off + 1] = o1;
      } else {
        md = std::max(md, updateGeneric<Log, Max>(e, Min, Mout + off, Min + off));
        o0 = Mout[off];
        o1 = Mout[off + 1];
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
    md = std::max(md, update<Log, Max>(e, Min, Pin, Mout + L_.msgOff[e], Min + L_.msgOff[e]));
  refreshProd<Log>(v, Mout, Pout);
  return md;
}

template <bool Log, bool Max>
[[gnu::noinline]] double LoopyBP::updateGeneric(std::uint32_t e, const double* M, double* dst, const double* old) {
  double* out = out_.data();
  if (!computeGeneric<Log, Max>(e, M, out))
    inconsistent("the message to '" + g_.variable(L_.edgeVar[e]).name() + "' is zero");
  const double diff = finish<Log>(e, out, old);
  std::copy(out, out + L_.card[L_.edgeVar[e]], dst);
  return diff;
}

// ---------------------------------------------------------------------------------
// Runs.

InferenceResult LoopyBP::run() {
  const bool mx = p_.semiring == BPSemiring::MaxProduct;
  if (p_.logDomain) return mx ? runImpl<true, true>() : runImpl<true, false>();
  return mx ? runImpl<false, true>() : runImpl<false, false>();
}

template <bool Log, bool Max>
InferenceResult LoopyBP::runImpl() {
  const Stopwatch clock;
  for (std::size_t a = 0; a < L_.numFactors(); ++a)
    if (logScale_[a] == kNegInf) inconsistent("factor " + std::to_string(a) + " is zero everywhere");
  for (VarId v = 0; v < L_.numVariables(); ++v)
    if (psiLogScale_[v] == kNegInf) inconsistent("the local potential of '" + g_.variable(v).name() + "' is zero");
  if (!warm_) initMessages();
  else resetZeroMessages();

  const std::uint32_t ne = static_cast<std::uint32_t>(L_.numEdges());
  const double tol = p_.tolerance;
  std::size_t passes = 0;
  double maxDiff = 0.0;
  StopReason stop = StopReason::IterationLimit;
  double* M = msg_.data();
  // prod_ must hold psi times every message into each variable (for pairMessage); in
  // the sequential schedules the messages into v change only while v is swept.
  prod_.resize(psi_.size());
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  for (std::uint32_t v = 0; v < n; ++v) refreshProd<Log>(v, M, prod_.data());
  auto sweep = [&](std::uint32_t v, double& md) {
    md = std::max(md, sweepVariable<Log, Max>(v, M, prod_.data(), M, prod_.data()));
  };

  if (ne == 0) {
    stop = StopReason::Converged;
  } else if (p_.schedule == BPSchedule::Residual) {
    next_.resize(msg_.size());
    std::vector<double> res(ne);
    const double* P = prod_.data();
    for (std::uint32_t e = 0; e < ne; ++e) res[e] = update<Log, Max>(e, M, P, &next_[L_.msgOff[e]], M + L_.msgOff[e]);
    IndexedMaxHeap heap(res);
    const std::size_t limit = p_.maxIterations * static_cast<std::size_t>(ne);
    std::size_t updates = 0;
    for (;;) {
      if (heap.topKey() <= tol) {
        stop = StopReason::Converged;
        break;
      }
      if (updates >= limit) break;
      if (updates % 1024 == 0 && clock.seconds() > p_.maxSeconds) {
        stop = StopReason::TimeLimit;
        break;
      }
      const std::uint32_t e = heap.top();
      std::copy(&next_[L_.msgOff[e]], &next_[L_.msgOff[e + 1]], M + L_.msgOff[e]);
      heap.update(e, 0.0);
      ++updates;
      if (p_.progress && updates % ne == 0) p_.progress({updates / ne, heap.topKey(), clock.seconds()});
      const std::uint32_t i = L_.edgeVar[e], a = L_.edgeFactor[e];
      refreshProd<Log>(i, M, prod_.data());
      for (std::uint32_t e2 = L_.varEdgeBegin[i]; e2 < L_.varEdgeBegin[i + 1]; ++e2) {
        const std::uint32_t b = L_.edgeFactor[e2];
        if (b == a) continue;
        for (std::uint32_t q = L_.factorEdgeBegin[b]; q < L_.factorEdgeBegin[b + 1]; ++q) {
          const std::uint32_t e3 = L_.factorEdges[q];
          if (e3 == e2) continue;
          heap.update(e3, update<Log, Max>(e3, M, P, &next_[L_.msgOff[e3]], M + L_.msgOff[e3]));
        }
      }
    }
    passes = (updates + ne - 1) / ne;
    maxDiff = heap.topKey();
  } else {
    if (p_.schedule == BPSchedule::Parallel) {
      next_.resize(msg_.size());
      prodNext_.resize(prod_.size());
    }
    while (passes < p_.maxIterations) {
      if (clock.seconds() > p_.maxSeconds) {
        stop = StopReason::TimeLimit;
        break;
      }
      double md = 0.0;
      switch (p_.schedule) {
        case BPSchedule::Parallel: {
          for (std::uint32_t v = 0; v < n; ++v)
            md = std::max(md, sweepVariable<Log, Max>(v, M, prod_.data(), next_.data(), prodNext_.data()));
          msg_.swap(next_);
          prod_.swap(prodNext_);
          M = msg_.data();
          break;
        }
        case BPSchedule::Sequential:
          for (std::uint32_t v = 0; v < n; ++v) sweep(v, md);
          break;
        case BPSchedule::Random:
          std::shuffle(order_.begin(), order_.end(), rng_);
          for (std::uint32_t v : order_) sweep(v, md);
          break;
        case BPSchedule::Residual: break;
      }
      ++passes;
      maxDiff = md;
      if (p_.progress) p_.progress({passes, md, clock.seconds()});
      if (md <= tol) {
        stop = StopReason::Converged;
        break;
      }
    }
  }

  InferenceResult r;
  r.method = "bp";
  r.stop = stop;
  r.iterations = passes;
  r.maxDiff = maxDiff;
  beliefs<Log, Max>(r);
  if constexpr (Max) decodeMap<Log>(r);
  r.seconds = clock.seconds();
  return r;
}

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
    double* cav = scratch_.data();
    for (std::uint32_t p = 0; p < ar; ++p) {
      const std::uint32_t e = L_.factorEdges[fb + p];
      if (!cavity<Log>(L_.edgeVar[e], e, M, cav + p * mc))
        inconsistent("the belief of factor " + std::to_string(a) + " is zero");
      states_[p] = 0;
    }
    const double* T = &table_[L_.tableOff[a]];
    const std::size_t size = f.size();
    // B = f * prod of cavities, in the working domain or (logArith) with logarithms.
    auto fill = [&](bool logArith) {
      for (std::size_t idx = 0; idx < size; ++idx) {
        double v = logArith ? toLogValue<Log>(T[idx]) : T[idx];
        for (std::uint32_t p = 0; p < ar; ++p) {
          const double c = cav[p * mc + states_[p]];
          v = logArith ? v + toLogValue<Log>(c) : v * c;
        }
        B[idx] = v;
        for (std::uint32_t p = 0; p < ar; ++p) {
          if (++states_[p] < f.cards()[p]) break;
          states_[p] = 0;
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

template <bool Log>
void LoopyBP::decodeMap(InferenceResult& r) {
  const std::size_t n = L_.numVariables(), mc = L_.maxCard;
  const double* M = msg_.data();
  std::vector<std::size_t> x(n, 0);
  std::vector<std::uint8_t> fixed(n, 0), queued(n, 0);
  std::vector<std::uint32_t> queue;
  queue.reserve(n);
  std::vector<double> score(mc), best(mc);
  double* cav = scratch_.data();
  for (std::uint32_t root = 0; root < n; ++root) {
    if (queued[root]) continue;
    queue.clear();
    queue.push_back(root);
    queued[root] = 1;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
      const std::uint32_t v = queue[qi], c = L_.card[v];
      for (std::uint32_t s = 0; s < c; ++s) score[s] = toLogValue<Log>(psi_[L_.psiOff[v] + s]);
      for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
        const std::uint32_t a = L_.edgeFactor[e], k = L_.edgePos[e], fb = L_.factorEdgeBegin[a], ar = L_.arity(a);
        const Factor& f = g_.factor(a);
        bool ok = true;
        for (std::uint32_t p = 0; p < ar; ++p) {
          states_[p] = 0;
          const std::uint32_t e2 = L_.factorEdges[fb + p], j = L_.edgeVar[e2];
          if (p != k && !fixed[j]) ok = ok && cavity<Log>(j, e2, M, cav + p * mc);
        }
        std::fill(best.begin(), best.begin() + c, kNegInf);
        const double* T = &table_[L_.tableOff[a]];
        for (std::size_t idx = 0; ok && idx < f.size(); ++idx) {
          double val = toLogValue<Log>(T[idx]);
          for (std::uint32_t p = 0; p < ar && val != kNegInf; ++p) {
            if (p == k) continue;
            const VarId j = f.vars()[p];
            if (fixed[j]) val = states_[p] == x[j] ? val : kNegInf;
            else val += toLogValue<Log>(cav[p * mc + states_[p]]);
          }
          best[states_[k]] = std::max(best[states_[k]], val);
          for (std::uint32_t p = 0; p < ar; ++p) {
            if (++states_[p] < f.cards()[p]) break;
            states_[p] = 0;
          }
        }
        for (std::uint32_t s = 0; s < c; ++s) score[s] += best[s];
        for (std::uint32_t p = 0; p < ar; ++p) {
          const std::uint32_t j = L_.edgeVar[L_.factorEdges[fb + p]];
          if (!queued[j]) {
            queued[j] = 1;
            queue.push_back(j);
          }
        }
      }
      const double top = *std::max_element(score.begin(), score.begin() + c);
      std::size_t pick = 0;
      if (top != kNegInf)
        while (score[pick] < top - 1e-12 * std::max(1.0, std::abs(top))) ++pick;
      x[v] = pick;
      fixed[v] = 1;
    }
  }
  MapResult map;
  double s = g_.logScore(x);
  for (const auto& [v, st] : e_.hard())
    if (x[v] != st) s = kNegInf;
  for (const auto& [v, w] : e_.soft()) s += w[x[v]] > 0.0 ? std::log(w[x[v]]) : kNegInf;
  map.assignment = std::move(x);
  map.logScore = s;
  map.feasible = s > kNegInf;
  map.exact = false;
  r.map = std::move(map);
}

}  // namespace loci
