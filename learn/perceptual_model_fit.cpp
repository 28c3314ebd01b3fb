#include "learn/perceptual_model_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace loci::learn {

namespace {

// falloff = 1 / k; its standard error by the delta method, se(k) / k^2.
FittedConstant falloff(const BernoulliRateFitResult& r, std::size_t j) {
  FittedConstant c;
  c.value = 1.0 / r.rates[j];
  if (r.standardErrors[j]) c.standardError = *r.standardErrors[j] / (r.rates[j] * r.rates[j]);
  return c;
}

}  // namespace

OnModelFit fitOnModel(const std::vector<OnLabel>& labels, const OnParams& start, const BernoulliRateFitParams& p) {
  std::vector<LabelledFeatures> records;
  const Eigen::Vector3d up = start.up.normalized();
  for (const OnLabel& l : labels) {
    const OnTerms& t = l.terms;
    LabelledFeatures r;
    r.label = l.on;
    r.features = {std::max(t.signedDistance, 0.0), std::max(-t.signedDistance, 0.0), std::max(t.comOffset, 0.0),
                  std::max(0.0, 1.0 - t.contactNormal.normalized().dot(up))};
    // No contact zone: S = 0 whatever the constants.
    if (t.stability == 0.0) r.offset = -std::numeric_limits<double>::infinity();
    records.push_back(std::move(r));
  }
  OnModelFit fit;
  fit.rates = BernoulliRateFit(p).fit(records);
  fit.separationFalloff = falloff(fit.rates, 0);
  fit.penetrationFalloff = falloff(fit.rates, 1);
  fit.stabilityFalloff = falloff(fit.rates, 2);
  fit.verticalityFalloff = falloff(fit.rates, 3);
  fit.params = start;
  fit.params.separationFalloff = fit.separationFalloff.value;
  fit.params.penetrationFalloff = fit.penetrationFalloff.value;
  fit.params.stabilityFalloff = fit.stabilityFalloff.value;
  fit.params.verticalityFalloff = fit.verticalityFalloff.value;
  return fit;
}

InModelFit fitInModel(const std::vector<InLabel>& labels, const InParams& start, const BernoulliRateFitParams& p) {
  std::vector<LabelledFeatures> records;
  for (const InLabel& l : labels) {
    LabelledFeatures r;
    r.label = l.in;
    r.features = {std::max(-l.terms.signedDistance, 0.0)};
    r.offset = l.terms.containment > 0.0 ? std::min(0.0, std::log(l.terms.containment)) : -std::numeric_limits<double>::infinity();
    records.push_back(std::move(r));
  }
  InModelFit fit;
  fit.rates = BernoulliRateFit(p).fit(records);
  fit.penetrationFalloff = falloff(fit.rates, 0);
  fit.params = start;
  fit.params.penetrationFalloff = fit.penetrationFalloff.value;
  return fit;
}

}  // namespace loci::learn
