#include "engine/approx/trws_map.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "engine/approx/local_search_map.h"
#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "engine/graph/hidden_variable_encoding.h"

namespace loci {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
constexpr double kInf = std::numeric_limits<double>::infinity();

double maxOf(const double* x, std::size_t n) { return *std::max_element(x, x + n); }

// Change of one message entry: infinite when a state gained or lost its support.
double entryChange(double a, double b) {
  if (a == kNegInf || b == kNegInf) return a == b ? 0.0 : kInf;
  return std::abs(a - b);
}

}  // namespace

TrwsMap::TrwsMap(const FactorGraph& g, const Evidence& e, Params p) : p_(p) {
  LOCI_REQUIRE(p_.gapTolerance >= 0.0, "trws: the gap tolerance must be >= 0");
  LOCI_REQUIRE(p_.boundTolerance >= 0.0, "trws: the bound tolerance must be >= 0");
  LOCI_REQUIRE(p_.maxIterations >= 1, "trws: maxIterations must be at least 1");
  LOCI_REQUIRE(p_.stallIterations >= 1, "trws: stallIterations must be at least 1");
  zeroReason_ = zeroProbabilityReason(g, e);
  std::optional<HiddenVariableEncoding> encoded;
  try {
    conditioned_ = e.empty() ? g : condition(g, e);
    encoded.emplace(conditioned_);
  } catch (const InconsistentEvidence& x) {
    inconsistent(x.what());
  }
  const FactorGraph& pg = encoded->graph();
  original_ = encoded->numOriginalVariables();
  for (const Variable& v : pg.variables()) names_.push_back(v.name());
  model_ = PairwiseLogModel(pg, "trws");
  const std::size_t n = model_.numVariables();
  nodes_.assign(n, {});
  fwdOff_.resize(model_.edges.size());
  bwdOff_.resize(model_.edges.size());
  std::size_t off = 0;
  for (std::uint32_t k = 0; k < model_.edges.size(); ++k) {
    const PairwiseLogModel::Edge& ed = model_.edges[k];
    nodes_[ed.u].out.push_back(k);
    nodes_[ed.v].in.push_back(k);
    fwdOff_[k] = off;
    off += model_.card[ed.v];
    bwdOff_[k] = off;
    off += model_.card[ed.u];
  }
  msg_.assign(off, 0.0);
  dp_.assign(off, 0.0);
  for (Node& nd : nodes_) nd.gamma = 1.0 / double(std::max<std::size_t>({nd.in.size(), nd.out.size(), 1}));
}

void TrwsMap::reparametrised(VarId i, std::vector<double>& out) const {
  const std::size_t c = model_.card[i];
  out.assign(model_.unary(i), model_.unary(i) + c);
  // Messages are <= 0 and unaries < +inf, so -inf only accumulates: no NaN.
  for (std::uint32_t k : nodes_[i].in)
    for (std::size_t x = 0; x < c; ++x) out[x] += msg_[fwdOff_[k] + x];
  for (std::uint32_t k : nodes_[i].out)
    for (std::size_t x = 0; x < c; ++x) out[x] += msg_[bwdOff_[k] + x];
}

double TrwsMap::send(std::uint32_t e, bool forward, const std::vector<double>& hat) {
  const PairwiseLogModel::Edge& ed = model_.edges[e];
  const VarId from = forward ? ed.u : ed.v, to = forward ? ed.v : ed.u;
  const std::size_t cf = model_.card[from], ct = model_.card[to], cv = model_.card[ed.v];
  const double gamma = nodes_[from].gamma;
  const double* back = msg_.data() + (forward ? bwdOff_[e] : fwdOff_[e]);  // m_{to->from}
  double* m = msg_.data() + (forward ? fwdOff_[e] : bwdOff_[e]);
  const double* t = model_.pair(e);
  terms_.resize(cf);
  for (std::size_t xf = 0; xf < cf; ++xf) terms_[xf] = hat[xf] == kNegInf ? kNegInf : gamma * hat[xf] - back[xf];
  std::vector<double> out(ct, kNegInf);
  for (std::size_t xt = 0; xt < ct; ++xt)
    for (std::size_t xf = 0; xf < cf; ++xf) {
      const double th = forward ? t[xf * cv + xt] : t[xt * cv + xf];
      if (terms_[xf] != kNegInf && th != kNegInf) out[xt] = std::max(out[xt], terms_[xf] + th);
    }
  const double top = maxOf(out.data(), ct);
  if (top == kNegInf) inconsistent("no state of " + names_[to] + " is supported");
  double change = 0.0;
  for (std::size_t x = 0; x < ct; ++x) {
    const double v = out[x] == kNegInf ? kNegInf : out[x] - top;
    change = std::max(change, entryChange(v, m[x]));
    m[x] = v;
  }
  return change;
}

double TrwsMap::iterate() {
  double change = 0.0;
  const std::size_t n = model_.numVariables();
  for (VarId i = 0; i < n; ++i) {
    if (nodes_[i].out.empty()) continue;
    reparametrised(i, hat_);
    for (std::uint32_t k : nodes_[i].out) change = std::max(change, send(k, true, hat_));
  }
  for (VarId i = static_cast<VarId>(n); i-- > 0;) {
    if (nodes_[i].in.empty()) continue;
    reparametrised(i, hat_);
    for (std::uint32_t k : nodes_[i].in) change = std::max(change, send(k, false, hat_));
  }
  return change;
}

// B of the header: max-sum along every chain at once, in VarId order; dp_ holds, per
// edge, the chain's prefix maximum as a function of the edge's later end.
double TrwsMap::bound() {
  double B = model_.logConstant;
  std::vector<double> F;
  std::vector<double> hatTo;
  for (VarId i = 0; i < model_.numVariables(); ++i) {
    const Node& nd = nodes_[i];
    const std::size_t c = model_.card[i];
    reparametrised(i, hat_);
    const std::size_t chains = std::max<std::size_t>({nd.in.size(), nd.out.size(), 1});
    for (std::size_t k = 0; k < chains; ++k) {
      F.resize(c);
      for (std::size_t x = 0; x < c; ++x) {
        F[x] = hat_[x] == kNegInf ? kNegInf : nd.gamma * hat_[x];
        if (k < nd.in.size() && F[x] != kNegInf) F[x] += dp_[fwdOff_[nd.in[k]] + x];
      }
      if (k >= nd.out.size()) {
        B += maxOf(F.data(), c);
        continue;
      }
      const std::uint32_t e = nd.out[k];
      const VarId j = model_.edges[e].v;
      const std::size_t cj = model_.card[j];
      reparametrised(j, hatTo);
      const double* t = model_.pair(e);
      const double* mf = msg_.data() + fwdOff_[e];
      const double* mb = msg_.data() + bwdOff_[e];
      double* d = dp_.data() + fwdOff_[e];
      for (std::size_t xj = 0; xj < cj; ++xj) {
        d[xj] = kNegInf;
        if (hatTo[xj] == kNegInf) continue;
        for (std::size_t xi = 0; xi < c; ++xi) {
          const double th = t[xi * cj + xj];
          if (F[xi] == kNegInf || th == kNegInf) continue;
          // Both ends supported: both messages are finite here.
          d[xj] = std::max(d[xj], F[xi] + th - mb[xi] - mf[xj]);
        }
      }
    }
  }
  return B;
}

std::vector<std::size_t> TrwsMap::decode() const {
  const std::size_t n = model_.numVariables();
  std::vector<std::size_t> x(n, 0);
  std::vector<double> score;
  for (VarId i = 0; i < n; ++i) {
    const std::size_t c = model_.card[i];
    score.assign(model_.unary(i), model_.unary(i) + c);
    for (std::uint32_t k : nodes_[i].in) {
      const VarId u = model_.edges[k].u;
      const double* t = model_.pair(k) + x[u] * c;
      for (std::size_t s = 0; s < c; ++s) score[s] += t[s];
    }
    for (std::uint32_t k : nodes_[i].out)
      for (std::size_t s = 0; s < c; ++s) score[s] += msg_[bwdOff_[k] + s];
    x[i] = static_cast<std::size_t>(std::max_element(score.begin(), score.end()) - score.begin());
  }
  x.resize(original_);  // the hidden variables follow from the original ones
  return x;
}

InferenceResult TrwsMap::run() {
  const Stopwatch clock;
  InferenceResult r;
  r.method = "trws";
  r.stop = StopReason::IterationLimit;
  if (model_.logConstant == kNegInf) inconsistent("a constant factor is zero");
  MapResult best;
  best.logScore = kNegInf;
  best.upperBound = kInf;
  std::vector<double> history;  // the best bound after each iteration
  while (r.iterations < p_.maxIterations) {
    // At least one iteration runs, so there is always a labelling and a bound.
    if (r.iterations > 0 && clock.seconds() >= p_.maxSeconds) {
      r.stop = StopReason::TimeLimit;
      break;
    }
    r.maxDiff = iterate();
    ++r.iterations;
    r.updates += 2 * model_.edges.size();
    const double B = bound();
    if (B == kNegInf) inconsistent("the bound proves every assignment impossible");
    best.upperBound = std::min(*best.upperBound, B);
    std::vector<std::size_t> x = decode();
    const double s = conditioned_.logScore(x);
    if (s > best.logScore || best.assignment.empty()) {
      best.logScore = s;
      best.assignment = std::move(x);
    }
    const double scale = std::max(1.0, std::abs(*best.upperBound));
    if (*best.upperBound - best.logScore <= p_.gapTolerance * scale) {
      r.stop = StopReason::Converged;
      break;
    }
    history.push_back(*best.upperBound);
    if (history.size() > p_.stallIterations &&
        history[history.size() - 1 - p_.stallIterations] - history.back() <= p_.boundTolerance * scale) {
      r.stop = StopReason::BoundStalled;
      break;
    }
  }
  best.feasible = best.logScore > kNegInf;
  const auto certified = [&] {
    return best.feasible && *best.upperBound - best.logScore <= p_.gapTolerance * std::max(1.0, std::abs(*best.upperBound));
  };
  if (p_.polish && best.feasible && !certified()) {
    polish(best, p_.maxSeconds - clock.seconds());
    if (certified()) r.stop = StopReason::Converged;
  }
  best.exact = certified();
  r.map = std::move(best);
  r.seconds = clock.seconds();
  return r;
}

void TrwsMap::polish(MapResult& best, double secondsLeft) const {
  LocalSearchMapParams lp;
  lp.restarts = 0;
  lp.timeLimitSeconds = std::clamp(secondsLeft, 0.0, lp.timeLimitSeconds);
  const MapResult icm = LocalSearchMap(lp).run(conditioned_, best.assignment);
  if (icm.feasible && icm.logScore > best.logScore) best.logScore = icm.logScore, best.assignment = icm.assignment;
}

void TrwsMap::inconsistent(const std::string& where) const {
  throw InconsistentEvidence("trws: " + where + ": " + zeroReason_);
}

}  // namespace loci
