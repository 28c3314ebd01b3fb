#include "engine/approx/gibbs_sampler.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "engine/approx/local_search_map.h"
#include "engine/base/error.h"
#include "engine/graph/evidence.h"

namespace loci {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
}  // namespace

GibbsSampler::GibbsSampler(const FactorGraph& g, Params p)
    : params_(p), rng_(p.seed), graph_(g), cards_(g.cards()), clamp_(g.numVariables()), x_(g.numVariables(), 0) {
  slots_.resize(g.numVariables());
  for (std::size_t a = 0; a < g.numFactors(); ++a) {
    const Factor lf = g.factor(a).toLog();
    logTables_.push_back(lf.values());
    scopes_.push_back(lf.vars());
    std::vector<std::size_t> strides;
    for (VarId v : lf.vars()) {
      strides.push_back(lf.stride(v));
      slots_[v].push_back(Slot{a, strides.back()});
    }
    strides_.push_back(std::move(strides));
  }
  order_.resize(g.numVariables());
  std::iota(order_.begin(), order_.end(), VarId{0});
}

void GibbsSampler::clamp(VarId v, std::size_t state) {
  LOCI_REQUIRE(v < cards_.size() && state < cards_[v], "gibbs: clamp of an unknown variable or state");
  clamp_[v] = state;
  x_[v] = state;
}

void GibbsSampler::release(VarId v) {
  LOCI_REQUIRE(v < cards_.size(), "gibbs: release of an unknown variable");
  clamp_[v].reset();
}

void GibbsSampler::start(std::vector<std::size_t> state) {
  LOCI_REQUIRE(state.size() == cards_.size(), "gibbs: the start state needs one state per variable");
  for (VarId v = 0; v < state.size(); ++v) {
    if (clamp_[v]) state[v] = *clamp_[v];
    LOCI_REQUIRE(state[v] < cards_[v], "gibbs: start state out of range for variable " + graph_.variable(v).name());
  }
  x_ = std::move(state);
  if (logScore() == kNegInf) throw InconsistentEvidence("gibbs: the start state has probability zero");
  started_ = true;
  burnedIn_ = false;
}

void GibbsSampler::start() {
  Evidence e;
  for (VarId v = 0; v < clamp_.size(); ++v)
    if (clamp_[v]) e.clamp(v, *clamp_[v]);
  std::vector<std::size_t> zeros(cards_.size(), 0);
  for (VarId v = 0; v < clamp_.size(); ++v)
    if (clamp_[v]) zeros[v] = *clamp_[v];
  if (graph_.logScore(zeros) > kNegInf) {
    start(std::move(zeros));
    return;
  }
  LocalSearchMapParams lp;
  lp.seed = params_.seed;
  const MapResult m = LocalSearchMap(lp).run(e.empty() ? graph_ : condition(graph_, e), zeros);
  if (!m.feasible)
    throw InconsistentEvidence("gibbs: local search found no state of positive probability to start the chain from");
  start(m.assignment);
}

double GibbsSampler::logScore() const {
  double s = 0.0;
  for (std::size_t a = 0; a < logTables_.size(); ++a) {
    std::size_t idx = 0;
    for (std::size_t k = 0; k < scopes_[a].size(); ++k) idx += x_[scopes_[a][k]] * strides_[a][k];
    s += logTables_[a][idx];
    if (s == kNegInf) return s;
  }
  return s;
}

void GibbsSampler::logConditional(VarId v, std::vector<double>& out) const {
  out.assign(cards_[v], 0.0);
  for (const Slot& sl : slots_[v]) {
    std::size_t base = 0;
    const auto& scope = scopes_[sl.factor];
    for (std::size_t k = 0; k < scope.size(); ++k)
      if (scope[k] != v) base += x_[scope[k]] * strides_[sl.factor][k];
    const auto& t = logTables_[sl.factor];
    for (std::size_t s = 0; s < out.size(); ++s) out[s] += t[base + s * sl.stride];
  }
}

std::vector<double> GibbsSampler::conditional(VarId v) const {
  LOCI_REQUIRE(v < cards_.size(), "gibbs: conditional of an unknown variable");
  std::vector<double> p;
  logConditional(v, p);
  const double mx = *std::max_element(p.begin(), p.end());
  if (mx == kNegInf) throw InconsistentEvidence("gibbs: every state of " + graph_.variable(v).name() + " has probability zero");
  double total = 0.0;
  for (double& x : p) total += (x = std::exp(x - mx));
  for (double& x : p) x /= total;
  return p;
}

void GibbsSampler::resample(VarId v) {
  logConditional(v, scratch_);
  const double mx = *std::max_element(scratch_.begin(), scratch_.end());
  if (mx == kNegInf) throw InconsistentEvidence("gibbs: every state of " + graph_.variable(v).name() + " has probability zero");
  for (double& x : scratch_) x = std::exp(x - mx);
  x_[v] = rng_.categorical(scratch_);
}

void GibbsSampler::sweep() {
  if (!started_) start();
  if (params_.randomScan)
    for (std::size_t i = order_.size(); i > 1; --i) std::swap(order_[i - 1], order_[rng_.index(i)]);
  for (VarId v : order_)
    if (!clamp_[v]) resample(v);
  ++sweeps_;
}

const std::vector<std::size_t>& GibbsSampler::sample() {
  if (!started_) start();
  const std::size_t n = burnedIn_ ? params_.thinning : params_.burnIn;
  for (std::size_t i = 0; i < std::max<std::size_t>(n, burnedIn_ ? 1 : 0); ++i) sweep();
  burnedIn_ = true;
  return x_;
}

}  // namespace loci
