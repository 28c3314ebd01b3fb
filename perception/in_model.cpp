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

InTerms InModel::evaluate(const WorldShape& trajector, const WorldShape& container) const {
  return evaluate(trajector, container, shapeDistance(trajector, container));
}

InTerms InModel::evaluate(const WorldShape& trajector, const WorldShape& container, const SignedDistance& sd) const {
  InTerms t;
  t.signedDistance = sd.distance;
  t.penetration = sd.distance >= 0.0 ? 1.0 : std::exp(sd.distance / params_.penetrationFalloff);
  t.containment = containment(trajector, container);
  t.value = std::clamp(t.containment * t.penetration, 0.0, 1.0);
  return t;
}

}  // namespace loci
