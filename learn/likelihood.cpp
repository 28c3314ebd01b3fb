// The likelihood's tables (setValues), its records (prepare), inference per record
// (posterior) and the marginal and expected log-likelihoods. The pseudo-likelihood is
// in likelihood_pseudo.cpp; the gradient's last step in likelihood_gradient.cpp.
#include "learn/likelihood.h"

#include <cmath>
#include <limits>

#include "dsl/ground/chain_components.h"
#include "engine/base/error.h"
#include "engine/graph/clamped_graph.h"
#include "learn/learning_data.h"
#include "learn/likelihood_group.h"

namespace loci::learn {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
}  // namespace

Likelihood::Likelihood(TrainingSet& set, const std::vector<double>& values, Params p)
    : set_(set), params_(std::move(p)) {
  for (TrainingGroup& g : set_.groups()) groups_.emplace_back(g);
  setValues(values);
  for (Group& s : groups_) prepare(s);
}

Likelihood::~Likelihood() = default;

std::size_t Likelihood::numRecords() const { return set_.numRecords(); }

std::size_t Likelihood::numIncomplete() const {
  std::size_t n = 0;
  for (const Group& s : groups_) n += s.incomplete.size();
  return n;
}

std::vector<bool> Likelihood::unobservedPotentials() const {
  std::vector<bool> potential(values_.size(), true), observed(values_.size(), false);
  for (const Group& s : groups_)
    for (const dsl::ParamUse& u : s.uses())
      for (std::size_t v : u.values) {
        if (v == dsl::ParamUse::kLiteral || s.g->toValue[v] == TrainingGroup::kUnread) continue;
        const std::size_t path = s.g->toValue[v];
        if (u.role != dsl::ParamRole::Potential) potential[path] = false;
        else if (!s.incomplete.empty() || s.counts[u.factor][u.entries.front()] > 0.0) observed[path] = true;
      }
  std::vector<bool> out(values_.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = potential[k] && !observed[k];
  return out;
}

void Likelihood::setValues(const std::vector<double>& values) {
  LOCI_REQUIRE(values.size() == set_.paths().size(), "likelihood: one value per parameter path");
  values_ = values;
  for (Group& s : groups_) {
    FactorGraph& graph = s.g->model.graph;
    const std::vector<double> local = s.localValues(values_);
    for (std::size_t a : s.dependent) {
      for (std::size_t u : s.usesOf[a]) dsl::ParameterUses::fillLog(s.uses()[u], local, s.logTables[a]);
      const Factor& f = graph.factor(a);
      std::vector<double> lin(s.logTables[a].size());
      for (std::size_t i = 0; i < lin.size(); ++i) lin[i] = std::exp(s.logTables[a][i]);
      graph.setFactor(a, Factor(f.vars(), f.cards(), std::move(lin)));
    }
    for (const dsl::ChainComponent* c : s.normalised) {
      Factor z = dsl::ChainComponents::normaliserTable(graph, c->factors, c->parents, params_.maxComponentStates);
      std::vector<double>& lt = s.logTables[*c->normaliser];
      for (std::size_t i = 0; i < z.size(); ++i) lt[i] = std::log(z[i]);
      graph.setFactor(*c->normaliser, std::move(z));
    }
  }
}

InferenceResult Likelihood::infer(const FactorGraph& g) {
  InferOptions o = params_.inference;
  o.map = false;
  if (o.method == Method::JunctionTree && params_.loopyFallback) {
    try {
      return loci::infer(g, {}, o);
    } catch (const ModelTooLarge&) {
      o.method = Method::LoopyBP;
    }
  }
  InferenceResult r = loci::infer(g, {}, o);
  if (o.method == Method::LoopyBP) {
    ++loopyRuns_;
    if (!r.converged()) ++unconverged_;
  }
  return r;
}

double Likelihood::posterior(Group& s, const std::vector<std::size_t>* states, double coef,
                             std::vector<std::vector<double>>* weights) {
  const FactorGraph& graph = s.g->model.graph;
  Evidence e;
  if (states)
    for (VarId v = 0; v < states->size(); ++v)
      if ((*states)[v] != BoundRecord::kHidden) e.clamp(v, (*states)[v]);
  const ClampedGraph cg(graph, e);
  double logZ = cg.logConstant();
  if (logZ == kNegInf) throw InconsistentEvidence("the observed states have probability zero");
  std::optional<InferenceResult> r;
  if (cg.graph().numVariables() > 0) {
    r = infer(cg.graph());
    logZ += *r->logZ;
  }
  if (!weights) return logZ;
  // Scatter the reduced factors' marginals back to the full tables: the reduced graph
  // holds, in order, every factor with a free variable (clamped_graph.h).
  std::size_t reduced = 0;
  for (std::size_t a = 0; a < graph.numFactors(); ++a) {
    const Factor& f = graph.factor(a);
    std::size_t base = 0;
    std::vector<std::size_t> strides;
    for (VarId v : f.vars()) {
      if (states && (*states)[v] != BoundRecord::kHidden) base += (*states)[v] * f.stride(v);
      else strides.push_back(f.stride(v));
    }
    const bool anyFree = !strides.empty();
    const std::size_t j = anyFree ? reduced++ : 0;
    if (!s.wanted[a]) continue;
    std::vector<double>& w = (*weights)[a];
    if (!anyFree) {
      w[base] += coef;
      continue;
    }
    const Factor& m = r->factorMarginals[j];
    std::vector<std::size_t> idx(strides.size(), 0);
    std::size_t at = base;
    for (std::size_t t = 0; t < m.size(); ++t) {
      w[at] += coef * m[t];
      for (std::size_t k = 0; k < strides.size(); ++k) {
        at += strides[k];
        if (++idx[k] < m.cards()[k]) break;
        at -= strides[k] * m.cards()[k];
        idx[k] = 0;
      }
    }
  }
  return logZ;
}

void Likelihood::prepare(Group& s) {
  const FactorGraph& graph = s.g->model.graph;
  s.counts.assign(graph.numFactors(), {});
  for (std::size_t a = 0; a < graph.numFactors(); ++a) s.counts[a].assign(graph.factor(a).size(), 0.0);
  for (std::size_t i = 0; i < s.g->records.size(); ++i) {
    BoundRecord& r = s.g->records[i];
    const std::string where = LearningData::recordPath(r.index);
    if (!r.complete() && s.onlyAuxiliaryHidden(r)) s.completeAuxiliaries(r, where);
    // Hidden only in barren parts: complete on the rest, counted without inference.
    const std::vector<bool> skip = r.complete() ? std::vector<bool>() : s.barrenFactors(r);
    if (r.complete() || !skip.empty()) {
      if (completeScore(s, r.states, skip, &s.counts) == kNegInf)
        throw DataError(where, "the record contradicts the model: " + s.zeroFactor(r.states, skip) + " is 0 at its states");
      continue;
    }
    s.incomplete.push_back(i);
    try {
      posterior(s, &r.states, 0.0, nullptr);
    } catch (const InconsistentEvidence&) {
      throw DataError(where, "the record's observed states contradict the model's hard constraints");
    }
  }
}

double Likelihood::completeScore(const Group& s, const std::vector<std::size_t>& x, const std::vector<bool>& skip,
                                 std::vector<std::vector<double>>* counts) const {
  const FactorGraph& graph = s.g->model.graph;
  double score = 0.0;
  for (std::size_t a = 0; a < graph.numFactors(); ++a) {
    if (!skip.empty() && skip[a]) continue;
    const Factor& f = graph.factor(a);
    std::size_t idx = 0;
    for (VarId v : f.vars()) idx += x[v] * f.stride(v);
    score += s.logTables[a][idx];
    if (counts) (*counts)[a][idx] += 1.0;
  }
  return score;
}

double Likelihood::evaluate(const FactorTables* expected, std::vector<double>* gradient) {
  if (gradient) gradient->assign(values_.size(), 0.0);
  double total = 0.0;
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    Group& s = groups_[gi];
    std::vector<std::vector<double>> w;
    if (gradient) w = zeroWeights(s);
    for (std::size_t a = 0; a < s.counts.size(); ++a)
      for (std::size_t x = 0; x < s.counts[a].size(); ++x) {
        const double c = s.counts[a][x] + (expected && !(*expected)[gi][a].empty() ? (*expected)[gi][a][x] : 0.0);
        if (c == 0.0) continue;
        total += c * s.logTables[a][x];
        if (gradient && s.wanted[a]) w[a][x] += c;
      }
    if (!expected)
      for (std::size_t i : s.incomplete) total += posterior(s, &s.g->records[i].states, 1.0, gradient ? &w : nullptr);
    const double n = static_cast<double>(s.g->records.size());
    total -= n * posterior(s, nullptr, -n, gradient ? &w : nullptr);
    if (gradient) backpropagate(s, w, *gradient);
  }
  return total;
}

double Likelihood::logLikelihood(std::vector<double>* gradient) { return evaluate(nullptr, gradient); }

double Likelihood::expectedLogLikelihood(const FactorTables& expected, std::vector<double>* gradient) {
  LOCI_REQUIRE(expected.size() == groups_.size(), "expected counts: one table set per group");
  return evaluate(&expected, gradient);
}

FactorTables Likelihood::expectedCounts(double* logLikelihood) {
  FactorTables out;
  double total = 0.0;
  for (Group& s : groups_) {
    std::vector<std::vector<double>> e = zeroWeights(s);
    for (std::size_t a = 0; a < s.counts.size(); ++a)
      for (std::size_t x = 0; x < s.counts[a].size(); ++x)
        if (s.counts[a][x] != 0.0) total += s.counts[a][x] * s.logTables[a][x];
    for (std::size_t i : s.incomplete) total += posterior(s, &s.g->records[i].states, 1.0, &e);
    total -= static_cast<double>(s.g->records.size()) * posterior(s, nullptr, 0.0, nullptr);
    out.push_back(std::move(e));
  }
  if (logLikelihood) *logLikelihood = total;
  return out;
}

}  // namespace loci::learn
