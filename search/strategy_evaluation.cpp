#include "search/strategy_evaluation.h"

#include "engine/base/error.h"

namespace loci {

void StepEvaluation::print(std::ostream& os) const {
  os << "step '" << object << "': " << views.size() << " views, covered " << coveredMass << " (q " << detection
     << ", " << nbvStopName(stop) << "), cost " << cost << ", success cost " << successCost;
}

void StrategyEvaluation::summarise() {
  LOCI_REQUIRE(!steps.empty(), "StrategyEvaluation::summarise: no steps");
  const std::size_t n = steps.size();
  double failCost = 0.0, sumS = 0.0, reach = 1.0, sumC = 0.0;
  for (const auto& s : steps) {
    const double pFailHere = reach * (1.0 - s.detection);
    failCost += pFailHere * (sumS + s.cost);
    sumS += s.successCost;
    sumC += s.cost;
    reach *= s.detection;
  }
  detection = reach;
  costSuccess = sumS;
  const double pFail = 1.0 - detection;
  costFailure = pFail > 0 ? failCost / pFail : sumC;
  foundOnFailure.clear();
  double prefix = 1.0;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    prefix *= steps[k].detection;
    double suffix = 1.0;
    for (std::size_t j = k + 1; j < n; ++j) suffix *= steps[j].detection;
    foundOnFailure.push_back({steps[k].object, pFail > 0 ? prefix * (1.0 - suffix) / pFail : prefix});
  }
}

double StrategyEvaluation::detect(const CellDensity& density) const {
  LOCI_REQUIRE(!steps.empty(), "StrategyEvaluation::detect: no steps");
  LOCI_REQUIRE(density.grid().equals(steps.back().density.cells.grid()) && targetCovered.size() == density.size(),
               "StrategyEvaluation::detect: the density is on another grid");
  if (!(density.mass() > 0)) return 0.0;
  double covered = 0.0;
  for (std::size_t c = 0; c < density.size(); ++c)
    if (targetCovered[c]) covered += density.values()[c];
  double landmarks = 1.0;
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) landmarks *= steps[k].detection;
  return landmarks * covered / density.mass();
}

void StrategyEvaluation::print(std::ostream& os) const {
  os << "StrategyEvaluation(" << strategy << ", " << strategyKindName(kind) << "): detection " << detection
     << ", cost success " << costSuccess << ", cost failure " << costFailure << "\n";
  for (const auto& s : steps) {
    os << "  ";
    s.print(os);
    os << "\n";
  }
}

}  // namespace loci
