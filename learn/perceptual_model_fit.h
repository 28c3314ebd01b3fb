// Fitting the constants of the ON and IN perceptual models (perception/on_model.h,
// perception/in_model.h) to labelled trajector/landmark pairs by BernoulliRateFit:
// each criterion is exp(-feature / falloff), so with rates k = 1 / falloff
//   ON:  log ON = -d+ k_sep - d- k_pen - s+ k_stab - (1 - n.up) k_vert,  label On(x, y)
//        (d the signed distance, d+ = max(d, 0), d- = max(-d, 0), s the centre of
//        mass's distance outside the support polygon, n the contact normal)
//   IN:  log IN = log IN_con - d- k_pen,  label In(x, y)
// Labelled pairs carry the model's terms (OnModel/InModel::evaluate: the features do
// not depend on the constants); pairs without a contact zone (S = 0) or with no
// volume inside the container (IN_con = 0) say nothing about the constants and are
// skipped when labelled false.
#pragma once

#include <optional>
#include <vector>

#include "learn/bernoulli_rate_fit.h"
#include "perception/in_model.h"
#include "perception/on_model.h"

namespace loci::learn {

struct OnLabel {
  OnTerms terms;  // from OnModel::evaluate with negligible = 0 (every term computed)
  bool on = false;
};

struct InLabel {
  InTerms terms;
  bool in = false;
};

// A fitted constant and its standard error (nullopt: not identified by the labels).
struct FittedConstant {
  double value = 0.0;
  std::optional<double> standardError;
};

struct OnModelFit {
  OnParams params;  // the given params with the four falloffs fitted
  FittedConstant separationFalloff, penetrationFalloff, stabilityFalloff, verticalityFalloff;
  BernoulliRateFitResult rates;  // k_sep, k_pen, k_stab, k_vert
};

struct InModelFit {
  InParams params;
  FittedConstant penetrationFalloff;
  BernoulliRateFitResult rates;  // k_pen
};

// `start` gives everything that is not fitted (the up direction, contact parameters).
OnModelFit fitOnModel(const std::vector<OnLabel>& labels, const OnParams& start = {}, const BernoulliRateFitParams& p = {});
InModelFit fitInModel(const std::vector<InLabel>& labels, const InParams& start = {}, const BernoulliRateFitParams& p = {});

}  // namespace loci::learn
