#include "kb/default/detector_model.h"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "engine/base/error.h"

namespace loci {

namespace {

double binomial(std::size_t k, std::size_t n, double p) {
  if (k > n) return 0.0;
  if (p <= 0) return k == 0 ? 1.0 : 0.0;
  if (p >= 1) return k == n ? 1.0 : 0.0;
  const double dn = static_cast<double>(n), dk = static_cast<double>(k);
  return std::exp(std::lgamma(dn + 1) - std::lgamma(dk + 1) - std::lgamma(dn - dk + 1) + dk * std::log(p) +
                  (dn - dk) * std::log1p(-p));
}

}  // namespace

void DetectorModel::check() const {
  LOCI_REQUIRE(std::isfinite(truePositive) && truePositive >= 0 && truePositive <= 1,
               "detector true-positive rate must be in [0, 1]");
  LOCI_REQUIRE(std::isfinite(trueNegative) && trueNegative >= 0 && trueNegative <= 1,
               "detector true-negative rate must be in [0, 1]");
}

double DetectorModel::countProbability(std::size_t reported, std::size_t present) const {
  double p = trueNegative * binomial(reported, present, truePositive);
  if (reported > 0) p += (1 - trueNegative) * binomial(reported - 1, present, truePositive);
  return p;
}

std::vector<double> DetectorModel::countLikelihood(std::size_t reported, std::size_t maxCount) const {
  std::vector<double> l(maxCount + 1);
  for (std::size_t n = 0; n < maxCount; ++n) l[n] = countProbability(reported, n);
  // "maxCount or more" includes enough objects to explain the report.
  l[maxCount] = countProbability(reported, std::max(maxCount, reported));
  return l;
}

std::vector<double> DetectorModel::presenceLikelihood(bool reported, std::size_t maxCount) const {
  std::vector<double> l(maxCount + 1);
  l[0] = reported ? 1 - trueNegative : trueNegative;
  for (std::size_t n = 1; n <= maxCount; ++n) l[n] = reported ? truePositive : 1 - truePositive;
  return l;
}

void DetectorModel::print(std::ostream& os) const {
  os << "detector {true_positive: " << truePositive << ", true_negative: " << trueNegative << "}";
}

bool DetectorModel::equals(const DetectorModel& other, double tol) const {
  return std::abs(truePositive - other.truePositive) <= tol && std::abs(trueNegative - other.trueNegative) <= tol;
}

}  // namespace loci
