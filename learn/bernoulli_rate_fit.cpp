#include "learn/bernoulli_rate_fit.h"

#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "engine/base/error.h"
#include "learn/standard_errors.h"

namespace loci::learn {

namespace {

// log(1 - e^z) for z <= 0, accurate near both ends.
double log1mExp(double z) { return z > -0.693 ? std::log(-std::expm1(z)) : std::log1p(-std::exp(z)); }

}  // namespace

double BernoulliRateFit::logLikelihood(const std::vector<LabelledFeatures>& records, const std::vector<double>& u,
                                       std::vector<double>* gradient) {
  const std::size_t n = u.size();
  std::vector<double> k(n);
  for (std::size_t j = 0; j < n; ++j) k[j] = std::exp(u[j]);
  if (gradient) gradient->assign(n, 0.0);
  double total = 0.0;
  for (const LabelledFeatures& r : records) {
    double z = r.offset;
    for (std::size_t j = 0; j < n; ++j) z -= k[j] * r.features[j];
    // d/dz of the record's term: y - (1 - y) p / (1 - p); dz/du_j = -k_j f_j.
    double dz;
    if (r.label) {
      total += z;
      dz = 1.0;
    } else {
      total += log1mExp(z);
      dz = -std::exp(z - log1mExp(z));
    }
    if (gradient)
      for (std::size_t j = 0; j < n; ++j) (*gradient)[j] -= dz * k[j] * r.features[j];
  }
  return total;
}

BernoulliRateFitResult BernoulliRateFit::fit(const std::vector<LabelledFeatures>& records) const {
  LOCI_REQUIRE(!records.empty(), "rate fit: no records");
  const std::size_t n = records.front().features.size();
  std::vector<LabelledFeatures> used;
  for (std::size_t i = 0; i < records.size(); ++i) {
    const LabelledFeatures& r = records[i];
    LOCI_REQUIRE(r.features.size() == n, "rate fit: record " + std::to_string(i) + " has a different number of features");
    bool anyFeature = false;
    for (double f : r.features) {
      LOCI_REQUIRE(std::isfinite(f) && f >= 0.0, "rate fit: record " + std::to_string(i) + " has a feature outside [0, inf)");
      anyFeature = anyFeature || f > 0.0;
    }
    LOCI_REQUIRE(!(r.offset > 0.0) && !std::isnan(r.offset), "rate fit: record " + std::to_string(i) + " has an offset above 0");
    if (r.offset == -std::numeric_limits<double>::infinity()) {
      if (r.label) throw InvalidArgument("rate fit: record " + std::to_string(i) + " is labelled 1 where the model gives probability 0");
      continue;
    }
    if (!r.label && !anyFeature && r.offset == 0.0)
      throw InvalidArgument("rate fit: record " + std::to_string(i) + " is labelled 0 where the model gives probability 1");
    used.push_back(r);
  }
  const std::vector<double> lower(n, std::log(params_.minRate)), upper(n, std::log(params_.maxRate));
  const Optimiser opt(params_.optimiser);
  const OptimiserResult o = opt.maximise(
      [&](const std::vector<double>& u, std::vector<double>& g) { return logLikelihood(used, u, &g); },
      std::vector<double>(n, std::log(params_.initialRate)), lower, upper);
  BernoulliRateFitResult res;
  res.records = used.size();
  res.evaluations = o.evaluations;
  res.stop = o.stop;
  res.message = o.message;
  res.logLikelihood = o.value;
  std::vector<std::size_t> active;
  for (std::size_t j = 0; j < n; ++j) {
    res.rates.push_back(std::exp(o.x[j]));
    const double slack = 1e-6 * (upper[j] - lower[j]);
    if (o.x[j] > lower[j] + slack && o.x[j] < upper[j] - slack) active.push_back(j);
  }
  const auto gradient = [&](const std::vector<double>& u) {
    std::vector<double> g;
    logLikelihood(used, u, &g);
    return g;
  };
  const Eigen::MatrixXd information = -numericalHessian(gradient, o.x, active, params_.hessianStep);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(active.size()), static_cast<Eigen::Index>(active.size()));
  for (std::size_t a = 0; a < active.size(); ++a)
    j(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(a)) = res.rates[active[a]];
  const auto se = standardErrors(information, nullptr, j);
  res.standardErrors.assign(n, std::nullopt);
  for (std::size_t a = 0; a < active.size(); ++a) res.standardErrors[active[a]] = se[a];
  return res;
}

}  // namespace loci::learn
