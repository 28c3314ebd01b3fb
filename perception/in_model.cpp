#include "perception/in_model.h"

#include <algorithm>
#include <cmath>

#include "engine/base/error.h"

namespace loci {

InModel::InModel(InParams params) : params_(std::move(params)) {
  LOCI_REQUIRE(params_.penetrationFalloff > 0.0, "InParams: penetrationFalloff must be positive");
}

void InTerms::print(std::ostream& os) const {
  os << "IN " << value << " = IN_con " << containment << " * IN_pen " << penetration << " (signed distance "
     << signedDistance << ")";
}

double InModel::containment(const WorldShape& trajector, const WorldShape& container) const {
  double inside = 0.0;
  for (const auto& part : trajector.parts()) inside += intersectionVolume(part, container.hull(), params_.intersection);
  return std::clamp(inside / trajector.volume(), 0.0, 1.0);
}

double InModel::penetrationTerm(double d) const {
  return d >= 0.0 ? 1.0 : std::exp(d / params_.penetrationFalloff);
}

double InModel::averagedPenetrationTerm(double lo, double hi) const {
  LOCI_REQUIRE(lo <= hi, "InModel::averagedPenetrationTerm: needs lo <= hi");
  const double f = params_.penetrationFalloff;
  if (hi - lo <= 1e-12 * f) return penetrationTerm(lo);
  double total = std::max(hi, 0.0) - std::max(lo, 0.0);  // IN_pen = 1 where d >= 0
  if (lo < 0.0) total += f * (std::exp(std::min(hi, 0.0) / f) - std::exp(lo / f));
  return total / (hi - lo);
}

InTerms InModel::evaluate(const WorldShape& trajector, const WorldShape& container) const {
  return evaluate(trajector, container, shapeDistance(trajector, container));
}

InTerms InModel::evaluate(const WorldShape& trajector, const WorldShape& container, const SignedDistance& sd) const {
  InTerms t;
  t.signedDistance = sd.distance;
  t.penetration = penetrationTerm(sd.distance);
  t.containment = containment(trajector, container);
  t.value = std::clamp(t.containment * t.penetration, 0.0, 1.0);
  return t;
}

}  // namespace loci
