// Bound-constrained maximisation with NLopt's gradient-based local optimisers: the
// one place loci learning calls NLopt. A run stops when the objective changes by less
// than relativeTolerance (relative), the point by less than parameterTolerance
// (relative), or at maxEvaluations / maxSeconds; the result says which, and keeps the
// best point evaluated. A non-finite objective or gradient stops the run (reason
// NonFinite) with the best finite point, so no NaN leaves it.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace loci::learn {

enum class OptimiserAlgorithm {
  LBFGS,            // limited-memory BFGS (NLOPT_LD_LBFGS), the default
  MMA,              // method of moving asymptotes (NLOPT_LD_MMA)
  CCSAQ,            // conservative convex separable approximation (NLOPT_LD_CCSAQ)
  SLSQP,            // sequential quadratic programming (NLOPT_LD_SLSQP)
  TruncatedNewton,  // preconditioned truncated Newton with restarts (NLOPT_LD_TNEWTON_PRECOND_RESTART)
  VariableMetric,   // shifted limited-memory variable metric, rank 2 (NLOPT_LD_VAR2)
};
std::string toString(OptimiserAlgorithm a);
// "lbfgs", "mma", "ccsaq", "slsqp", "tnewton", "var2"; nullopt otherwise.
std::optional<OptimiserAlgorithm> parseOptimiserAlgorithm(const std::string& name);

enum class OptimiserStop {
  Converged,        // a tolerance was met (NLopt's success codes)
  EvaluationLimit,  // maxEvaluations
  TimeLimit,        // maxSeconds
  RoundoffLimited,  // no further progress possible in floating point (usually at the optimum)
  NonFinite,        // the objective or its gradient was not finite at a point tried
  Failure,          // NLopt failed otherwise (the message says how)
};
std::string toString(OptimiserStop s);

struct OptimiserParams {
  OptimiserAlgorithm algorithm = OptimiserAlgorithm::LBFGS;
  double relativeTolerance = 1e-10;  // on the objective
  double parameterTolerance = 1e-8;  // on the point
  std::size_t maxEvaluations = 2000;
  double maxSeconds = std::numeric_limits<double>::infinity();
};

struct OptimiserResult {
  std::vector<double> x;
  double value = 0.0;
  std::size_t evaluations = 0;
  OptimiserStop stop = OptimiserStop::Failure;
  std::string message;  // NLopt's result code, in words
};

class Optimiser {
 public:
  using Params = OptimiserParams;
  // The objective: its value at x, and its gradient into `gradient` (same size as x).
  using Objective = std::function<double(const std::vector<double>& x, std::vector<double>& gradient)>;

  Optimiser() = default;
  explicit Optimiser(Params p) : params_(p) {}

  // Maximises f over the box [lower, upper] from x0 (clamped into the box).
  OptimiserResult maximise(const Objective& f, std::vector<double> x0, const std::vector<double>& lower,
                           const std::vector<double>& upper) const;

 private:
  Params params_;
};

}  // namespace loci::learn
