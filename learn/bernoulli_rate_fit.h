// Maximum likelihood for labels whose probability decays exponentially in non-negative
// features, the form of the ON/IN perceptual models (each criterion exp(-f / falloff)):
//   p(label = 1 | f) = exp(o - k . f),  f >= 0, rates k >= 0, offset o <= 0
//   L(k) = sum_r [ y_r log p_r + (1 - y_r) log(1 - p_r) ]
//   dL/dk_j = sum_r f_rj [ (1 - y_r) p_r / (1 - p_r) - y_r ]
// L is concave in k. NLopt maximises it over the log-rates u = log k (rates of very
// different scales, e.g. 1/5 mm and 1/0.2, stay well conditioned), u in
// [log minRate, log maxRate]; standard errors from the inverse observed information
// over u (learn/standard_errors.h), delta method to k. Records with p = 0 whatever k
// (o = -inf) carry no information and are skipped when labelled 0; labelled 1 they
// are an InvalidArgument naming the record, as is a label 0 with p = 1 whatever k.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "learn/optimiser.h"

namespace loci::learn {

struct LabelledFeatures {
  std::vector<double> features;  // f >= 0
  double offset = 0.0;           // o <= 0 (may be -inf)
  bool label = false;
};

struct BernoulliRateFitParams {
  OptimiserParams optimiser;
  double minRate = 1e-6;
  double maxRate = 1e8;
  double initialRate = 1.0;
  double hessianStep = 1e-4;
};

struct BernoulliRateFitResult {
  std::vector<double> rates;
  std::vector<std::optional<double>> standardErrors;  // of the rates; nullopt: not identified or at a bound
  double logLikelihood = 0.0;
  std::size_t records = 0;  // used (informative) records
  std::size_t evaluations = 0;
  OptimiserStop stop = OptimiserStop::Failure;
  std::string message;
};

class BernoulliRateFit {
 public:
  using Params = BernoulliRateFitParams;

  BernoulliRateFit() = default;
  explicit BernoulliRateFit(Params p) : params_(p) {}

  // All records need the same number of features.
  BernoulliRateFitResult fit(const std::vector<LabelledFeatures>& records) const;
  // L and dL/du at log-rates u (used by fit; public for tests).
  static double logLikelihood(const std::vector<LabelledFeatures>& records, const std::vector<double>& u,
                              std::vector<double>* gradient);

 private:
  Params params_;
};

}  // namespace loci::learn
