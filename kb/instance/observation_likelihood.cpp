#include "kb/instance/observation_likelihood.h"

#include <cmath>
#include <string>

#include "engine/base/error.h"

namespace loci {

std::vector<double> observationLikelihood(const PropertyObservation& o, const PropertyModel& property) {
  LOCI_REQUIRE(o.property == property.name(),
               "observation of '" + o.property + "' used for property '" + property.name() + "'");
  const std::size_t k = property.numValues();
  if (o.form == PropertyObservation::Form::Label) {
    LOCI_REQUIRE(std::isfinite(o.confidence) && o.confidence >= 0 && o.confidence <= 1,
                 "confidence must be in [0, 1]");
    const std::size_t l = property.valueIndexOrThrow(o.label);
    LOCI_REQUIRE(k > 1 || o.confidence == 1, "a one-valued property needs confidence 1");
    std::vector<double> f(k, k > 1 ? (1 - o.confidence) / static_cast<double>(k - 1) : 0.0);
    f[l] = o.confidence;
    return f;
  }
  std::vector<double> f(k, -1.0);
  double total = 0;
  for (const auto& [name, p] : o.distribution) {
    const std::size_t v = property.valueIndexOrThrow(name);
    LOCI_REQUIRE(f[v] < 0, "value '" + name + "' listed twice");
    LOCI_REQUIRE(std::isfinite(p) && p >= 0 && p <= 1, "probability of '" + name + "' must be in [0, 1]");
    f[v] = p;
    total += p;
  }
  for (std::size_t v = 0; v < k; ++v)
    LOCI_REQUIRE(f[v] >= 0, "distribution lacks value '" + property.values()[v] + "'");
  LOCI_REQUIRE(std::abs(total - 1) <= 1e-3, "distribution sums to " + std::to_string(total) + ", not 1");
  for (double& x : f) x /= total;
  return f;
}

}  // namespace loci
