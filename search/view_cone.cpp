#include "search/view_cone.h"

#include <cmath>

#include "engine/base/error.h"

namespace loci {

Eigen::Vector3d ViewCone::forward() const {
  return {std::cos(tilt) * std::cos(pan), std::cos(tilt) * std::sin(pan), std::sin(tilt)};
}

Eigen::Vector3d ViewCone::left() const { return {-std::sin(pan), std::cos(pan), 0.0}; }

Eigen::Vector3d ViewCone::up() const {
  return {-std::sin(tilt) * std::cos(pan), -std::sin(tilt) * std::sin(pan), std::cos(tilt)};
}

void ViewCone::check() const {
  LOCI_REQUIRE(position.allFinite() && std::isfinite(pan) && std::isfinite(tilt), "ViewCone: pose must be finite");
  LOCI_REQUIRE(horizontalFov > 0 && horizontalFov < M_PI && verticalFov > 0 && verticalFov < M_PI,
               "ViewCone: fields of view must be in (0, pi)");
  LOCI_REQUIRE(std::isfinite(maxRange) && minRange >= 0 && minRange < maxRange,
               "ViewCone: ranges need 0 <= minRange < maxRange");
}

ViewCone::Frame ViewCone::frame() const {
  Frame fr;
  fr.position = position;
  fr.forward = forward();
  fr.left = left();
  fr.up = up();
  fr.tanHalfH = std::tan(horizontalFov / 2);
  fr.tanHalfV = std::tan(verticalFov / 2);
  fr.minRange2 = minRange * minRange;
  fr.maxRange2 = maxRange * maxRange;
  return fr;
}

void ViewCone::bounds(Eigen::Vector3d& lower, Eigen::Vector3d& upper) const {
  const Eigen::Vector3d f = forward(), l = left(), u = up();
  const double th = std::tan(horizontalFov / 2), tv = std::tan(verticalFov / 2);
  lower = position;
  upper = position;
  for (int sl : {-1, 1})
    for (int su : {-1, 1}) {
      const Eigen::Vector3d corner = position + maxRange * (f + sl * th * l + su * tv * u);
      lower = lower.cwiseMin(corner);
      upper = upper.cwiseMax(corner);
    }
  const Eigen::Vector3d r = Eigen::Vector3d::Constant(maxRange);
  lower = lower.cwiseMax(position - r);
  upper = upper.cwiseMin(position + r);
}

void ViewCone::print(std::ostream& os) const {
  os << "ViewCone(at [" << position.transpose() << "], pan " << pan << ", tilt " << tilt << ", fov " << horizontalFov
     << " x " << verticalFov << ", range " << minRange << ".." << maxRange << ")";
}

bool ViewCone::equals(const ViewCone& other, double tol) const {
  return (position - other.position).norm() <= tol && std::abs(pan - other.pan) <= tol &&
         std::abs(tilt - other.tilt) <= tol && std::abs(horizontalFov - other.horizontalFov) <= tol &&
         std::abs(verticalFov - other.verticalFov) <= tol && std::abs(minRange - other.minRange) <= tol &&
         std::abs(maxRange - other.maxRange) <= tol;
}

}  // namespace loci
