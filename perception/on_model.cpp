#include "perception/on_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {

OnModel::OnModel(OnParams params) : params_(std::move(params)) {
  LOCI_REQUIRE(params_.separationFalloff > 0.0 && params_.penetrationFalloff > 0.0 &&
                   params_.stabilityFalloff > 0.0 && params_.verticalityFalloff > 0.0,
               "OnParams: falloff constants must be positive");
  LOCI_REQUIRE(params_.up.allFinite() && params_.up.norm() > 0.0, "OnParams: up must be a non-zero vector");
  LOCI_REQUIRE(params_.contact.tolerance >= 0.0, "OnParams: contact tolerance must be non-negative");
}

void OnTerms::print(std::ostream& os) const {
  os << "ON " << value << " = D " << distance << " * S " << stability << " * V " << verticality
     << " (signed distance " << signedDistance << ", centre-of-mass offset " << comOffset << ", normal ["
     << contactNormal.x() << ", " << contactNormal.y() << ", " << contactNormal.z() << "])";
}

double OnModel::distanceTerm(double d) const {
  return d >= 0.0 ? std::exp(-d / params_.separationFalloff) : std::exp(d / params_.penetrationFalloff);
}

double OnModel::zeroBeyondGap() const {
  if (!(params_.negligible > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(0.0, params_.separationFalloff * std::log(1.0 / params_.negligible));
}

namespace {

// Integral of exp(-|d| / f) over the part of [lo, hi] on one side of 0: f on the side
// d >= 0 is the separation falloff, on d < 0 the penetration falloff.
double twoSidedExponentialIntegral(double lo, double hi, double separation, double penetration) {
  double total = 0.0;
  if (hi > 0.0) {
    const double a = std::max(lo, 0.0);
    total += separation * (std::exp(-a / separation) - std::exp(-hi / separation));
  }
  if (lo < 0.0) {
    const double b = std::min(hi, 0.0);
    total += penetration * (std::exp(b / penetration) - std::exp(lo / penetration));
  }
  return total;
}

}  // namespace

double OnModel::averagedDistanceTerm(double lo, double hi) const {
  LOCI_REQUIRE(lo <= hi, "OnModel::averagedDistanceTerm: needs lo <= hi");
  if (hi - lo <= 1e-12 * std::max(params_.separationFalloff, params_.penetrationFalloff)) return distanceTerm(lo);
  return twoSidedExponentialIntegral(lo, hi, params_.separationFalloff, params_.penetrationFalloff) / (hi - lo);
}

double OnModel::verticalityTerm(const Eigen::Vector3d& n) const {
  const double cosTilt = std::clamp(n.dot(params_.up.normalized()), -1.0, 1.0);
  return std::exp(-(1.0 - cosTilt) / params_.verticalityFalloff);
}

OnTerms OnModel::evaluate(const WorldShape& trajector, const WorldShape& landmark) const {
  return evaluate(trajector, landmark, contactOf(partDistances(trajector, landmark)));
}

SignedDistance OnModel::contactOf(const std::vector<SignedDistance>& pairs) const {
  SignedDistance best = nearest(pairs);
  const Eigen::Vector3d up = params_.up.normalized();
  double bestUp = best.normal.dot(up);
  for (const auto& d : pairs) {
    if (d.distance <= best.distance + params_.contact.tolerance && d.normal.dot(up) > bestUp) {
      bestUp = d.normal.dot(up);
      best.normal = d.normal;
    }
  }
  return best;
}

OnTerms OnModel::evaluate(const WorldShape& trajector, const WorldShape& landmark, const SignedDistance& sd) const {
  OnTerms t;
  t.signedDistance = sd.distance;
  t.contactNormal = sd.normal;
  t.distance = distanceTerm(sd.distance);
  t.verticality = verticalityTerm(sd.normal);
  const Eigen::Vector3d up = params_.up.normalized();
  if (!(t.distance * t.verticality >= params_.negligible)) return t;  // value stays 0

  const ContactRegion region = contactRegion(trajector, landmark, sd.distance, up, params_.contact);
  if (region.polygon.empty()) return t;
  t.comOffset = region.polygon.signedDistance(region.project(trajector.centreOfMass()));
  t.stability = t.comOffset <= 0.0 ? 1.0 : std::exp(-t.comOffset / params_.stabilityFalloff);
  t.value = std::clamp(t.distance * t.stability * t.verticality, 0.0, 1.0);
  return t;
}

}  // namespace loci
