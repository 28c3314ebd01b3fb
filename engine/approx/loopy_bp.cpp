// LoopyBP's front: construction, the working tables, warm starts, message access, and
// run(), which checks the model, picks the schedule and collects the results. The
// kernels are in bp_kernels.h, each schedule in bp_schedule_<name>.cpp, the beliefs
// and log Z in bp_beliefs.cpp, MAP decoding in bp_map_decoding.cpp.
#include "engine/approx/loopy_bp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>
#include <utility>

#include "engine/approx/bp_kernels.h"
#include "engine/base/error.h"
#include "engine/base/stopwatch.h"

namespace loci {

using bp::kNegInf;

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

std::string toString(BPFallback f) {
  switch (f) {
    case BPFallback::None: return "none";
    case BPFallback::Damping: return "damping";
    case BPFallback::Residual: return "residual";
  }
  return "unknown";
}

std::optional<BPFallback> parseBPFallback(const std::string& name) {
  for (BPFallback f : {BPFallback::None, BPFallback::Damping, BPFallback::Residual})
    if (toString(f) == name) return f;
  return std::nullopt;
}

namespace {

// Whether a and b have their zeros at the same entries (the spaces may differ).
bool sameZeros(const Factor& a, const Factor& b) {
  if (a.size() != b.size()) return false;
  auto zero = [](const Factor& f, std::size_t i) { return f.space() == Space::Log ? f[i] == kNegInf : f[i] == 0.0; };
  for (std::size_t i = 0; i < a.size(); ++i)
    if (zero(a, i) != zero(b, i)) return false;
  return true;
}

}  // namespace

LoopyBP::LoopyBP(FactorGraph g, Params p) : LoopyBP(std::move(g), Evidence{}, p) {}

LoopyBP::LoopyBP(FactorGraph g, const Evidence& e, Params p) : LoopyBP(nullptr, std::move(g), e, p) {}

InferenceResult LoopyBP::solve(const FactorGraph& g, const Evidence& e, const Params& p) {
  return LoopyBP(&g, FactorGraph{}, e, p).run();
}

FactorGraph& LoopyBP::ownedGraph() {
  if (borrowed_) {
    own_ = *borrowed_;
    borrowed_ = nullptr;
  }
  return own_;
}

LoopyBP::LoopyBP(const FactorGraph* borrowed, FactorGraph own, const Evidence& e, Params p)
    : borrowed_(borrowed), own_(std::move(own)), e_(e), p_(p), L_(graph()), rng_(p.seed) {
  e_.validate(graph());
  setParams(p);
  const std::size_t n = L_.numVariables(), nf = L_.numFactors(), ne = L_.numSlots();
  work_.resize(1);
  makeWork(work_[0]);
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
    for (std::uint32_t k = L_.varEdgeBegin[v]; k < L_.varEdgeEnd[v]; ++k) fast = fast && fast_[k];
    fastVar_[v] = fast;
  }
}

void LoopyBP::setParams(const Params& p) {
  LOCI_REQUIRE(p.damping >= 0.0 && p.damping < 1.0, "loopy BP: damping must be in [0, 1)");
  LOCI_REQUIRE(p.tolerance >= 0.0, "loopy BP: tolerance must be >= 0");
  LOCI_REQUIRE(!(p.maxSeconds < 0.0) && !std::isnan(p.maxSeconds), "loopy BP: time limit must be >= 0");
  LOCI_REQUIRE(p.fallbackDamping > 0.0 && p.fallbackDamping < 1.0, "loopy BP: fallback damping must be in (0, 1)");
  LOCI_REQUIRE(p.oscillationWindow > 0, "loopy BP: the oscillation window must be at least one pass");
  const bool convert = warm_ && p.logDomain != p_.logDomain;
  if (convert)
    for (double& m : msg_) m = p.logDomain ? (m > 0.0 ? std::log(m) : kNegInf) : std::exp(m);
  const bool reload = p.logDomain != p_.logDomain;
  dropLocalState();
  p_ = p;
  setDamping(p.damping);
  rng_ = SeededRandom(p.seed);
  if (reload && !(logScale_.empty() && psiLogScale_.empty())) loadAll();  // not during construction
}

void LoopyBP::setDamping(double d) {
  p_.damping = d;
  logDamp_ = d > 0.0 ? std::log(d) : kNegInf;
  logKeep_ = std::log1p(-d);
}

void LoopyBP::makeWork(Work& w) const {
  w.cav.assign(std::max<std::size_t>(1, L_.maxArity) * L_.maxCard, 0.0);
  w.out.assign(L_.maxCard, 0.0);
  w.acc.assign(L_.maxCard, 0.0);
  w.states.assign(std::max<std::size_t>(1, L_.maxArity), 0);
}

void LoopyBP::setFactor(std::size_t i, Factor f) {
  domainsValid_ = domainsValid_ && sameZeros(graph().factor(i), f);
  ownedGraph().setFactor(i, std::move(f));
  loadFactor(i);
  if (L_.role[i] == FactorRole::Unary) {
    const VarId v = graph().factor(i).vars()[0];
    loadPsi(v);
    dirty_.push_back(static_cast<std::uint32_t>(v));  // only the messages out of v change
  } else if (L_.role[i] == FactorRole::Message) {
    // Only the factor's own messages change; marking its variables recomputes them.
    for (VarId v : graph().factor(i).vars()) dirty_.push_back(static_cast<std::uint32_t>(v));
  } else {
    dropLocalState();
  }
}

void LoopyBP::setEvidence(const Evidence& e) {
  e.validate(graph());
  e_ = e;
  domainsValid_ = false;
  dropLocalState();
  for (VarId v = 0; v < L_.numVariables(); ++v) loadPsi(v);
}

void LoopyBP::reset() {
  warm_ = false;
  dropLocalState();
}

void LoopyBP::loadAll() {
  for (std::size_t a = 0; a < L_.numFactors(); ++a) loadFactor(a);
  for (VarId v = 0; v < L_.numVariables(); ++v) loadPsi(v);
}

void LoopyBP::setScale(double& slot, double logScale) {
  if ((slot == kNegInf) != (logScale == kNegInf)) logScale == kNegInf ? ++zeroScales_ : --zeroScales_;
  slot = logScale;
}

void LoopyBP::loadFactor(std::size_t a) {
  const Factor& f = graph().factor(a);
  const bool fLog = f.space() == Space::Log;
  if (L_.role[a] == FactorRole::Constant) {
    setScale(logScale_[a], fLog ? f[0] : (f[0] > 0.0 ? std::log(f[0]) : kNegInf));
    return;
  }
  const double mx = f.maxValue();
  const double lmx = fLog ? mx : (mx > 0.0 ? std::log(mx) : kNegInf);
  setScale(logScale_[a], lmx);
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
  setScale(psiLogScale_[v], scale);
}

void LoopyBP::initMessages() {
  msg_.resize(L_.numMessageEntries());
  for (std::uint32_t e = 0; e < L_.numSlots(); ++e) {
    const std::uint32_t c = L_.card[L_.edgeVar[e]];
    const double u = p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c;
    std::fill(&msg_[L_.msgOff[e]], &msg_[L_.msgOff[e]] + c, u);
  }
  warm_ = true;
  zeroMessage_ = false;
  dropLocalState();
}

void LoopyBP::resetZeroMessages() {
  const double zero = p_.logDomain ? kNegInf : 0.0;
  for (std::uint32_t e = 0; e < L_.numSlots(); ++e) {
    if (!L_.live(e)) continue;  // a free slot's entries are never read
    const std::uint32_t c = L_.card[L_.edgeVar[e]];
    double* m = &msg_[L_.msgOff[e]];
    if (std::find(m, m + c, zero) == m + c) continue;
    const double u = p_.logDomain ? -std::log(static_cast<double>(c)) : 1.0 / c;
    std::fill(m, m + c, u);
    dropLocalState();
  }
  zeroMessage_ = false;
}

void LoopyBP::inconsistent(const std::string& where) const {
  throw InconsistentEvidence("loopy BP: " + where + ": " + zeroProbabilityReason(graph(), e_));
}

std::vector<double> LoopyBP::message(std::size_t a, VarId v) const {
  LOCI_REQUIRE(v < L_.numVariables(), "loopy BP: no variable " + std::to_string(v));
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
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
  for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
    if (L_.edgeFactor[e] != a) continue;
    if (!warm_) initMessages();
    dropLocalState();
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

InferenceResult LoopyBP::run() {
  const bool mx = p_.semiring == BPSemiring::MaxProduct;
  if (p_.logDomain) return mx ? runImpl<true, true>() : runImpl<true, false>();
  return mx ? runImpl<false, true>() : runImpl<false, false>();
}

template <bool Log, bool Max>
InferenceResult LoopyBP::runImpl() {
  const Stopwatch clock;
  if (zeroScales_ > 0) {  // name the first
    for (std::size_t a = 0; a < L_.numFactors(); ++a)
      if (logScale_[a] == kNegInf) inconsistent("factor " + std::to_string(a) + " is zero everywhere");
    for (VarId v = 0; v < L_.numVariables(); ++v)
      if (psiLogScale_[v] == kNegInf) inconsistent("the local potential of '" + graph().variable(v).name() + "' is zero");
  }
  // A local warm start reuses the last run's residuals and beliefs; they are dropped
  // now and kept again only when this run ends normally. Its messages hold no zero
  // unless the last run wrote one, so the check of every message is skipped then.
  const bool local = localWarmStarts();
  if (!warm_) initMessages();
  else if (!(local && resValid_ && !zeroMessage_)) resetZeroMessages();
  resStart_ = local && resValid_ && prod_.size() == psi_.size();
  beliefStart_ = resStart_ && beliefsValid_;
  dropLocalState();

  // prod_ must hold psi times every message into each variable (for pairMessage); the
  // schedules keep it so: after a local change only the changed variables' are stale.
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  touched_.assign(n, 0);
  if (resStart_) {
    for (std::uint32_t v : dirty_) refreshProd<Log>(v, msg_.data(), prod_.data()), touched_[v] = 1;
  } else {
    prod_.resize(psi_.size());
    for (std::uint32_t v = 0; v < n; ++v) refreshProd<Log>(v, msg_.data(), prod_.data());
  }

  std::vector<RunStage> stages;
  ScheduleRun s;
  if (L_.numEdges() == 0) s.stop = StopReason::Converged;
  else if (p_.fallback == BPFallback::None) s = runSchedule<Log, Max>(clock);
  else s = runStages<Log, Max>(clock, stages);

  InferenceResult r;
  r.method = "bp";
  r.stop = s.stop;
  r.iterations = s.passes;
  r.updates = s.updates;
  r.maxDiff = s.maxDiff;
  r.stages = std::move(stages);
  beliefs<Log, Max>(r);
  if (ArcConsistency::anyZero(r.marginals)) {
    if (!domainsValid_) domains_ = ArcConsistency::run(e_.empty() ? graph() : condition(graph(), e_));
    domainsValid_ = true;
    r.underflow = ArcConsistency::keptZeros(domains_, r.marginals);
  }
  resValid_ = local;
  beliefsValid_ = local && !p_.factorBeliefs;
  dirty_.clear();
  if constexpr (Max) decodeMap<Log>(r);
  r.seconds = clock.seconds();
  return r;
}

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runSchedule(const Stopwatch& clock) {
  switch (p_.schedule) {
    case BPSchedule::Parallel: return runParallel<Log, Max>(clock);
    case BPSchedule::Sequential: return runSequential<Log, Max>(clock);
    case BPSchedule::Random: return runRandom<Log, Max>(clock);
    case BPSchedule::Residual: return runResidual<Log, Max>(clock);
  }
  throw InvalidArgument("loopy BP: unknown schedule");
}

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runStages(const Stopwatch& clock, std::vector<RunStage>& stages) {
  const Params user = p_;
  auto restore = [&] {
    detectOscillation_ = false;
    p_.maxIterations = user.maxIterations;
    p_.schedule = user.schedule;
    setDamping(user.damping);
  };
  ScheduleRun total;
  try {
    for (int raised = 0;; ++raised) {
      // Damping is raised at most three times; the last stage runs to a limit.
      detectOscillation_ = p_.schedule != BPSchedule::Residual && !(p_.fallback == BPFallback::Damping && raised == 3);
      std::ostringstream what;
      what << toString(p_.schedule);
      if (p_.damping > 0.0) what << ", damping " << p_.damping;
      const ScheduleRun s = runSchedule<Log, Max>(clock);
      total.passes += s.passes;
      total.updates += s.updates;
      total.maxDiff = s.maxDiff;
      total.stop = s.stop;
      stages.push_back({what.str(), s.passes, s.maxDiff, s.stop});
      if (s.stop != StopReason::Oscillation) break;
      p_.maxIterations -= s.passes;
      if (p_.fallback == BPFallback::Residual) p_.schedule = BPSchedule::Residual;
      else setDamping(p_.damping < p_.fallbackDamping ? p_.fallbackDamping : 1.0 - 0.5 * (1.0 - p_.damping));
    }
  } catch (...) {
    restore();
    throw;
  }
  restore();
  if (stages.size() == 1) stages.clear();  // it never changed course
  return total;
}

LoopyBP::ScheduleRun LoopyBP::passLoop(const Stopwatch& clock, const std::function<double()>& pass) {
  const double tol = p_.tolerance;
  ScheduleRun s;
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestPass = 0;
  while (s.passes < p_.maxIterations) {
    if (clock.seconds() > p_.maxSeconds) {
      s.stop = StopReason::TimeLimit;
      break;
    }
    const double md = pass();
    ++s.passes;
    s.updates += L_.numEdges();
    s.maxDiff = md;
    if (p_.progress) p_.progress({s.passes, md, clock.seconds()});
    if (md <= tol) {
      s.stop = StopReason::Converged;
      break;
    }
    if (md < best) {
      best = md;
      bestPass = s.passes;
    } else if (detectOscillation_ && s.passes - bestPass >= p_.oscillationWindow) {
      s.stop = StopReason::Oscillation;
      break;
    }
  }
  return s;
}

}  // namespace loci
