#include "kb/instance/area_evidence.h"

#include <cmath>

#include "engine/base/error.h"

namespace loci {

std::vector<double> AreaPropertyEvidence::logLikelihood(std::size_t numValues) const {
  std::vector<double> l(numValues, 0.0);
  for (const auto& f : factors) {
    LOCI_REQUIRE(f.likelihood.size() == numValues, "evidence factor has the wrong size");
    for (std::size_t v = 0; v < numValues; ++v) l[v] += std::log(f.likelihood[v]);
  }
  return l;
}

std::vector<double> AreaObjectEvidence::logLikelihood(const DetectorModel& d, std::size_t maxCount) const {
  std::vector<double> l(maxCount + 1, 0.0);
  if (countReports > 0) {
    const auto c = d.countLikelihood(totalCount, maxCount);
    for (std::size_t n = 0; n <= maxCount; ++n) l[n] += std::log(c[n]);
  }
  for (bool r : presenceReports) {
    const auto p = d.presenceLikelihood(r, maxCount);
    for (std::size_t n = 0; n <= maxCount; ++n) l[n] += std::log(p[n]);
  }
  return l;
}

}  // namespace loci
