#include "learn/optimiser.h"

#include <nlopt.h>

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace loci::learn {

namespace {

nlopt_algorithm nloptAlgorithm(OptimiserAlgorithm a) {
  switch (a) {
    case OptimiserAlgorithm::LBFGS: return NLOPT_LD_LBFGS;
    case OptimiserAlgorithm::MMA: return NLOPT_LD_MMA;
    case OptimiserAlgorithm::CCSAQ: return NLOPT_LD_CCSAQ;
    case OptimiserAlgorithm::SLSQP: return NLOPT_LD_SLSQP;
    case OptimiserAlgorithm::TruncatedNewton: return NLOPT_LD_TNEWTON_PRECOND_RESTART;
    case OptimiserAlgorithm::VariableMetric: return NLOPT_LD_VAR2;
  }
  return NLOPT_LD_LBFGS;
}

// The callback's state: the objective, the best finite point, and whether a
// non-finite value stopped the run.
struct Run {
  const Optimiser::Objective* f;
  nlopt_opt opt;
  std::vector<double> x, g, best;
  double bestValue = -std::numeric_limits<double>::infinity();
  std::size_t evaluations = 0;
  bool nonFinite = false;
};

double callback(unsigned n, const double* x, double* grad, void* data) {
  Run& r = *static_cast<Run*>(data);
  r.x.assign(x, x + n);
  r.g.assign(n, 0.0);
  const double v = (*r.f)(r.x, r.g);
  ++r.evaluations;
  const bool finite = std::isfinite(v) && std::all_of(r.g.begin(), r.g.end(), [](double d) { return std::isfinite(d); });
  if (!finite) {
    r.nonFinite = true;
    nlopt_force_stop(r.opt);
    return -HUGE_VAL;
  }
  if (v > r.bestValue) {
    r.bestValue = v;
    r.best = r.x;
  }
  if (grad) std::copy(r.g.begin(), r.g.end(), grad);
  return v;
}

}  // namespace

std::string toString(OptimiserAlgorithm a) {
  switch (a) {
    case OptimiserAlgorithm::LBFGS: return "lbfgs";
    case OptimiserAlgorithm::MMA: return "mma";
    case OptimiserAlgorithm::CCSAQ: return "ccsaq";
    case OptimiserAlgorithm::SLSQP: return "slsqp";
    case OptimiserAlgorithm::TruncatedNewton: return "tnewton";
    case OptimiserAlgorithm::VariableMetric: return "var2";
  }
  return "?";
}

std::optional<OptimiserAlgorithm> parseOptimiserAlgorithm(const std::string& name) {
  for (auto a : {OptimiserAlgorithm::LBFGS, OptimiserAlgorithm::MMA, OptimiserAlgorithm::CCSAQ, OptimiserAlgorithm::SLSQP,
                 OptimiserAlgorithm::TruncatedNewton, OptimiserAlgorithm::VariableMetric})
    if (toString(a) == name) return a;
  return std::nullopt;
}

std::string toString(OptimiserStop s) {
  switch (s) {
    case OptimiserStop::Converged: return "converged";
    case OptimiserStop::EvaluationLimit: return "evaluation limit";
    case OptimiserStop::TimeLimit: return "time limit";
    case OptimiserStop::RoundoffLimited: return "roundoff limited";
    case OptimiserStop::NonFinite: return "non-finite objective";
    case OptimiserStop::Failure: return "failure";
  }
  return "?";
}

OptimiserResult Optimiser::maximise(const Objective& f, std::vector<double> x0, const std::vector<double>& lower,
                                    const std::vector<double>& upper) const {
  const std::size_t n = x0.size();
  LOCI_REQUIRE(lower.size() == n && upper.size() == n, "optimiser: bounds must match the point");
  for (std::size_t i = 0; i < n; ++i) x0[i] = std::clamp(x0[i], lower[i], upper[i]);
  OptimiserResult res;
  if (n == 0) {  // nothing to optimise: the value at the empty point
    std::vector<double> g;
    res.value = f(x0, g);
    res.evaluations = 1;
    res.stop = std::isfinite(res.value) ? OptimiserStop::Converged : OptimiserStop::NonFinite;
    res.message = "no free coordinates";
    return res;
  }
  Run run{&f, nlopt_create(nloptAlgorithm(params_.algorithm), static_cast<unsigned>(n)), {}, {}, x0};
  LOCI_REQUIRE(run.opt, "optimiser: NLopt could not create the algorithm");
  nlopt_set_lower_bounds(run.opt, lower.data());
  nlopt_set_upper_bounds(run.opt, upper.data());
  nlopt_set_max_objective(run.opt, callback, &run);
  nlopt_set_ftol_rel(run.opt, params_.relativeTolerance);
  nlopt_set_xtol_rel(run.opt, params_.parameterTolerance);
  nlopt_set_maxeval(run.opt, static_cast<int>(std::min<std::size_t>(params_.maxEvaluations, 1u << 30)));
  if (std::isfinite(params_.maxSeconds)) nlopt_set_maxtime(run.opt, params_.maxSeconds);
  double value = 0.0;
  std::vector<double> x = x0;
  const nlopt_result code = nlopt_optimize(run.opt, x.data(), &value);
  nlopt_destroy(run.opt);
  res.evaluations = run.evaluations;
  res.x = run.best.empty() ? x0 : run.best;
  res.value = run.bestValue;
  switch (code) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED: res.stop = OptimiserStop::Converged; break;
    case NLOPT_MAXEVAL_REACHED: res.stop = OptimiserStop::EvaluationLimit; break;
    case NLOPT_MAXTIME_REACHED: res.stop = OptimiserStop::TimeLimit; break;
    case NLOPT_ROUNDOFF_LIMITED: res.stop = OptimiserStop::RoundoffLimited; break;
    default: res.stop = run.nonFinite ? OptimiserStop::NonFinite : OptimiserStop::Failure; break;
  }
  res.message = nlopt_result_to_string(code);
  return res;
}

}  // namespace loci::learn
