// Learning a model's param("...") values from records (docs/learning.md). Methods:
//   MaximumLikelihood   maximises the (marginal) log-likelihood by NLopt with its
//                       gradient, clamped minus unclamped expectations
//                       (learn/likelihood.h); complete records need no inference of
//                       their own, incomplete ones one each per evaluation;
//   EM                  expectation-maximisation: the E-step takes expected counts
//                       from the marginals of each incomplete record, the M-step
//                       maximises the expected complete-data log-likelihood by NLopt;
//                       stops when the marginal log-likelihood gains less than
//                       emTolerance (relative) or after emIterations;
//   PseudoLikelihood    maximises sum_r sum_i log p(x_ri | x_r,-i), no inference (the
//                       fast option; complete records only).
// Every objective carries the penalty -(l2/2) |u|^2 on the free coordinates u
// (learn/parameterisation.h). Standard errors: ML and EM from the observed Fisher
// information of the marginal log-likelihood (its Hessian by central differences of
// the gradient), PL from the sandwich estimator (learn/standard_errors.h).
#pragma once

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "dsl/ground/grounder.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/parameter_set.h"
#include "dsl/semantic/model.h"
#include "learn/learning_data.h"
#include "learn/likelihood.h"
#include "learn/optimiser.h"
#include "learn/parameterisation.h"

namespace loci::learn {

enum class LearnMethod { MaximumLikelihood, EM, PseudoLikelihood };
std::string toString(LearnMethod m);  // "ml", "em", "pl"
std::optional<LearnMethod> parseLearnMethod(const std::string& name);

// What a run reports while it works (LearnerParams::progress).
struct LearnProgress {
  std::string phase;        // "optimise", "em", "standard errors"
  std::size_t step = 0;     // evaluations (EM: iterations; standard errors: coordinates done)
  std::size_t total = 0;    // the limit of step, when known (0: unknown)
  double objective = 0.0;   // the latest objective value
  double seconds = 0.0;
};

struct LearnerParams {
  LearnMethod method = LearnMethod::MaximumLikelihood;
  OptimiserParams optimiser;             // NLopt algorithm, tolerances, max evaluations
  ParameterisationParams parameters;     // bounds, fixed values, symmetric ties
  double l2 = 0.0;                       // penalty weight on the free coordinates
  LikelihoodParams likelihood;           // inference (junction tree; loopy BP fallback)
  dsl::GrounderParams grounding;         // e.g. placeholderParameters for learning from scratch
  std::size_t emIterations = 200;
  double emTolerance = 1e-9;             // relative gain of the marginal log-likelihood
  bool standardErrors = true;
  double hessianStep = 1e-4;             // relative step of the finite differences
  std::function<void(const LearnProgress&)> progress;
};

struct LearnedValue {
  std::vector<std::string> paths;  // one, or the tied ones
  dsl::ParamRole role = dsl::ParamRole::Potential;
  ValueStatus status = ValueStatus::Learned;
  double value = 0.0;
  double initial = 0.0;
  std::optional<double> standardError;  // learned values the data identify
  bool atBound = false;                 // a coordinate ended on its box bound
};

struct LearnResult {
  LearnMethod method = LearnMethod::MaximumLikelihood;
  std::vector<LearnedValue> values;
  double objective = 0.0;      // the maximised objective, penalty included
  double logLikelihood = 0.0;  // ML, EM: the marginal log-likelihood; PL: the pseudo-log-likelihood
  std::size_t records = 0, incompleteRecords = 0;
  std::size_t evaluations = 0;  // objective evaluations of the optimiser (EM: over all M-steps)
  std::size_t emIterations = 0;
  OptimiserStop stop = OptimiserStop::Failure;
  std::string message;            // why it stopped, in words
  std::string standardErrorMethod;
  std::size_t loopyRuns = 0, unconvergedRuns = 0;  // inference runs by loopy BP / not converged
  double seconds = 0.0;

  const LearnedValue* find(const std::string& path) const;
  // The learned values as a parameter layer (every path of every value).
  dsl::ParameterSet parameters() const;
  void print(std::ostream& os) const;
  nlohmann::ordered_json toJson() const;
};

class Learner {
 public:
  using Params = LearnerParams;

  Learner() = default;
  explicit Learner(Params p) : params_(std::move(p)) {}

  // Learns the values `model` reads, starting from those `initial` gives (may be null:
  // fallbacks, or placeholders with params.grounding.placeholderParameters).
  // `defaults` are the instances of records without their own (may be null when
  // every record has its own). Throws DataError (naming /records/i...) for bad data,
  // LearningError for a value that cannot be learned as asked, and the grounder's
  // errors for the model.
  LearnResult learn(const dsl::Model& model, const dsl::Instances* defaults, const dsl::ParameterSet* initial,
                    const LearningData& data) const;
  // The same on a training set already built (its records are completed in place).
  LearnResult learn(TrainingSet& set) const;

  const Params& params() const { return params_; }

 private:
  Params params_;
};

}  // namespace loci::learn
