#include "learn/learner.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "learn/standard_errors.h"

namespace loci::learn {

namespace {

// The objective of one method over the optimiser's coordinates u, with the penalty.
class Objective {
 public:
  Objective(const Parameterisation& par, Likelihood& lik, const LearnerParams& p, const Stopwatch& clock)
      : par_(par), lik_(lik), p_(p), clock_(clock) {}

  // The method's objective at u; with `expected` the EM M-step's Q.
  double operator()(const std::vector<double>& u, std::vector<double>* gradient, LearnMethod method,
                    const FactorTables* expected = nullptr) {
    lik_.setValues(par_.pathValues(u));
    std::vector<double> g;
    std::vector<double>* gp = gradient ? &g : nullptr;
    double v = 0.0;
    if (expected) v = lik_.expectedLogLikelihood(*expected, gp);
    else if (method == LearnMethod::PseudoLikelihood) v = lik_.pseudoLogLikelihood(gp);
    else v = lik_.logLikelihood(gp);
    double penalty = 0.0;
    for (double x : u) penalty += x * x;
    v -= 0.5 * p_.l2 * penalty;
    if (gradient) {
      *gradient = par_.chain(u, g);
      for (std::size_t k = 0; k < u.size(); ++k) (*gradient)[k] -= p_.l2 * u[k];
    }
    return v;
  }

  Optimiser::Objective forOptimiser(LearnMethod method, const FactorTables* expected, const std::string& phase,
                                    std::size_t& evaluations) {
    return [this, method, expected, phase, &evaluations](const std::vector<double>& u, std::vector<double>& grad) {
      const double v = (*this)(u, &grad, method, expected);
      ++evaluations;
      if (p_.progress) p_.progress(LearnProgress{phase, evaluations, p_.optimiser.maxEvaluations, v, clock_.seconds()});
      return v;
    };
  }

 private:
  const Parameterisation& par_;
  Likelihood& lik_;
  const LearnerParams& p_;
  const Stopwatch& clock_;
};

// EM: E-steps and NLopt M-steps until the marginal log-likelihood stops rising.
OptimiserResult runEm(Objective& objective, Likelihood& lik, const Parameterisation& par, std::vector<double> u,
                      const LearnerParams& p, const Stopwatch& clock, LearnResult& res) {
  double previous = -std::numeric_limits<double>::infinity();
  OptimiserResult last;
  last.x = u;
  last.stop = OptimiserStop::Converged;
  const Optimiser opt(p.optimiser);
  for (std::size_t it = 1; it <= p.emIterations; ++it) {
    lik.setValues(par.pathValues(u));
    double ll = 0.0;
    const FactorTables expected = lik.expectedCounts(&ll);
    res.emIterations = it;
    res.logLikelihood = ll;
    if (p.progress) p.progress(LearnProgress{"em", it, p.emIterations, ll, clock.seconds()});
    if (ll - previous <= p.emTolerance * std::abs(ll) || (it > 1 && lik.numIncomplete() == 0)) {
      last.message = "EM converged after " + std::to_string(it - 1) + " M-steps (last: " + last.message + ")";
      return last;
    }
    previous = ll;
    std::size_t evaluations = 0;
    last = opt.maximise(objective.forOptimiser(LearnMethod::EM, &expected, "em m-step", evaluations), u, par.lower(),
                        par.upper());
    res.evaluations += last.evaluations;
    if (last.stop == OptimiserStop::NonFinite || last.stop == OptimiserStop::Failure) return last;
    u = last.x;
  }
  last.x = u;
  last.stop = OptimiserStop::EvaluationLimit;
  last.message = "EM stopped at its iteration limit (" + std::to_string(p.emIterations) + ")";
  return last;
}

// Standard errors at u (see learner.h); fills res.values[i].standardError.
void standardErrors(Objective& objective, Likelihood& lik, const Parameterisation& par, const LearnerParams& p,
                    const std::vector<double>& u, const Stopwatch& clock, LearnResult& res) {
  std::vector<std::size_t> active;
  for (std::size_t k = 0; k < u.size(); ++k)
    if (!par.atBound(u, k)) active.push_back(k);
  const LearnMethod surface = p.method == LearnMethod::PseudoLikelihood ? LearnMethod::PseudoLikelihood : LearnMethod::MaximumLikelihood;
  std::size_t done = 0;
  const auto gradient = [&](const std::vector<double>& x) {
    std::vector<double> g;
    objective(x, &g, surface);
    if (p.progress && ++done % 2 == 0) p.progress(LearnProgress{"standard errors", done / 2, active.size(), 0.0, clock.seconds()});
    return g;
  };
  const Eigen::MatrixXd information = -numericalHessian(gradient, u, active, p.hessianStep);
  const Eigen::MatrixXd jFull = par.jacobian(u);
  Eigen::MatrixXd j(jFull.rows(), static_cast<Eigen::Index>(active.size()));
  for (std::size_t k = 0; k < active.size(); ++k) j.col(static_cast<Eigen::Index>(k)) = jFull.col(static_cast<Eigen::Index>(active[k]));
  std::optional<Eigen::MatrixXd> meat;
  if (surface == LearnMethod::PseudoLikelihood) {
    lik.setValues(par.pathValues(u));
    meat = Eigen::MatrixXd::Zero(information.rows(), information.cols());
    for (const auto& gr : lik.pseudoRecordGradients()) {
      const std::vector<double> gu = par.chain(u, gr);
      Eigen::VectorXd x(static_cast<Eigen::Index>(active.size()));
      for (std::size_t k = 0; k < active.size(); ++k) x(static_cast<Eigen::Index>(k)) = gu[active[k]];
      *meat += x * x.transpose();
    }
  }
  const auto se = learn::standardErrors(information, meat ? &*meat : nullptr, j);
  for (std::size_t v = 0; v < res.values.size(); ++v)
    if (res.values[v].status == ValueStatus::Learned && !res.values[v].atBound) res.values[v].standardError = se[v];
  res.standardErrorMethod = surface == LearnMethod::PseudoLikelihood
                                ? "sandwich H^-1 K H^-1 of the pseudo-log-likelihood (H by central differences of its gradient, "
                                  "K the sum of the records' gradient outer products), delta method to the values"
                                : "inverse observed Fisher information (Hessian of the marginal log-likelihood by central "
                                  "differences of its gradient), delta method to the values";
}

// The coordinates of learned potential values no record observes: their maximum is at
// 0, so they sit on their lower bound (Likelihood::unobservedPotentials).
std::vector<std::size_t> unobservedCoordinates(const Parameterisation& par, const Likelihood& lik) {
  const std::vector<bool> unobserved = lik.unobservedPotentials();
  std::vector<std::size_t> out;
  for (std::size_t v = 0; v < par.numValues(); ++v) {
    const LearnedValueInfo& info = par.values()[v];
    if (info.status != ValueStatus::Learned || info.role != dsl::ParamRole::Potential) continue;
    bool all = true;
    for (std::size_t p : info.paths) all = all && unobserved[p];
    if (all)
      for (std::size_t k : par.coordinatesOf(v)) out.push_back(k);
  }
  return out;
}

}  // namespace

LearnResult Learner::learn(const dsl::Model& model, const dsl::Instances* defaults, const dsl::ParameterSet* initial,
                           const LearningData& data) const {
  TrainingSet set = TrainingSet::build(model, defaults, initial, data, params_.grounding);
  return learn(set);
}

LearnResult Learner::learn(TrainingSet& set) const {
  const Stopwatch clock;
  const Parameterisation par(set, params_.parameters);
  Likelihood lik(set, par.pathValues(par.initial()), params_.likelihood);
  const std::vector<std::size_t> unobserved = unobservedCoordinates(par, lik);
  std::vector<double> start = par.initial();
  for (std::size_t k : unobserved) start[k] = par.lower()[k];
  Objective objective(par, lik, params_, clock);
  LearnResult res;
  res.method = params_.method;
  res.records = lik.numRecords();
  res.incompleteRecords = lik.numIncomplete();
  OptimiserResult opt;
  if (params_.method == LearnMethod::EM) {
    opt = runEm(objective, lik, par, start, params_, clock, res);
  } else {
    opt = Optimiser(params_.optimiser)
              .maximise(objective.forOptimiser(params_.method, nullptr, "optimise", res.evaluations), start,
                        par.lower(), par.upper());
    res.evaluations = opt.evaluations;
  }
  for (std::size_t k : unobserved) opt.x[k] = par.lower()[k];  // the optimiser stops short of the flat end
  const std::vector<double>& u = opt.x;
  res.stop = opt.stop;
  res.message = opt.message;
  res.objective = objective(u, nullptr, params_.method == LearnMethod::EM ? LearnMethod::MaximumLikelihood : params_.method);
  double penalty = 0.0;
  for (double x : u) penalty += x * x;
  res.logLikelihood = res.objective + 0.5 * params_.l2 * penalty;
  const std::vector<double> values = par.values(u);
  for (std::size_t v = 0; v < par.numValues(); ++v) {
    const LearnedValueInfo& info = par.values()[v];
    LearnedValue out;
    for (std::size_t p : info.paths) out.paths.push_back(set.paths()[p]);
    out.role = info.role;
    out.status = info.status;
    out.value = values[v];
    out.initial = set.initial()[info.paths.front()];
    for (std::size_t k : par.coordinatesOf(v)) out.atBound = out.atBound || par.atBound(u, k);
    LOCI_REQUIRE(std::isfinite(out.value), "learning produced a non-finite value for '" + out.paths.front() + "'");
    res.values.push_back(std::move(out));
  }
  if (params_.standardErrors && opt.stop != OptimiserStop::NonFinite) standardErrors(objective, lik, par, params_, u, clock, res);
  res.loopyRuns = lik.loopyRuns();
  res.unconvergedRuns = lik.unconvergedRuns();
  res.seconds = clock.seconds();
  return res;
}

}  // namespace loci::learn
