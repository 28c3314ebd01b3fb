#include "perception/relation_density.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"

namespace loci {

Eigen::Vector3d DensityGrid::cellCentre(std::size_t i, std::size_t j, std::size_t k) const {
  const Eigen::Vector3d step = (upper - lower).cwiseQuotient(
      Eigen::Vector3d(static_cast<double>(resolution[0]), static_cast<double>(resolution[1]), static_cast<double>(resolution[2])));
  return lower + Eigen::Vector3d((static_cast<double>(i) + 0.5) * step.x(), (static_cast<double>(j) + 0.5) * step.y(),
                                 (static_cast<double>(k) + 0.5) * step.z());
}

Eigen::Vector3d DensityGrid::cellCentre(std::size_t flat) const {
  const std::size_t i = flat % resolution[0];
  const std::size_t j = (flat / resolution[0]) % resolution[1];
  const std::size_t k = flat / (resolution[0] * resolution[1]);
  return cellCentre(i, j, k);
}

RelationDensity::RelationDensity(DensityGrid grid, std::vector<double> values)
    : grid_(std::move(grid)), values_(std::move(values)) {
  LOCI_REQUIRE(values_.size() == grid_.size(), "RelationDensity: value count does not match the grid");
}

std::size_t RelationDensity::argmax() const {
  return static_cast<std::size_t>(std::max_element(values_.begin(), values_.end()) - values_.begin());
}

void RelationDensity::print(std::ostream& os) const {
  const Eigen::Vector3d c = grid_.cellCentre(argmax());
  os << "RelationDensity(" << grid_.resolution[0] << "x" << grid_.resolution[1] << "x" << grid_.resolution[2]
     << ", peak " << values_[argmax()] << " at [" << c.x() << ", " << c.y() << ", " << c.z() << "])";
}

bool RelationDensity::equals(const RelationDensity& other, double tol) const {
  if (grid_.resolution != other.grid_.resolution || (grid_.lower - other.grid_.lower).norm() > tol ||
      (grid_.upper - other.grid_.upper).norm() > tol)
    return false;
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (std::abs(values_[i] - other.values_[i]) > tol) return false;
  return true;
}

RelationDensity relationDensity(SpatialRelation relation, const GeometrySpec& trajectorGeometry,
                                const Eigen::Quaterniond& trajectorOrientation, const WorldShape& landmark,
                                const DensityGrid& grid, const PerceptionParams& params) {
  LOCI_REQUIRE(relation == SpatialRelation::On || relation == SpatialRelation::In,
               "relationDensity: only On and In have a perceptual model");
  LOCI_REQUIRE(grid.size() > 0, "relationDensity: empty grid");
  LOCI_REQUIRE(grid.lower.allFinite() && grid.upper.allFinite() && (grid.lower.array() < grid.upper.array()).all(),
               "relationDensity: grid bounds must satisfy lower < upper");

  Pose origin;
  origin.orientation = trajectorOrientation.normalized();
  const WorldShape t0 = WorldShape::place(trajectorGeometry, origin);
  std::vector<ConvexPolytope> differences;
  for (const auto& a : t0.parts())
    for (const auto& b : landmark.parts()) differences.push_back(minkowskiDifference(a, b));

  const OnModel on(params.on);
  const InModel in(params.in);
  std::vector<double> values(grid.size(), 0.0);
  double total = 0.0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const Eigen::Vector3d x = grid.cellCentre(c);
    std::vector<SignedDistance> pairs;
    pairs.reserve(differences.size());
    for (const auto& m : differences) pairs.push_back(signedDistanceFromDifference(m, x));
    double v = 0.0;
    if (relation == SpatialRelation::On) {
      const SignedDistance sd = on.contactOf(pairs);
      if (on.distanceTerm(sd.distance) * on.verticalityTerm(sd.normal) >= params.on.negligible)
        v = on.evaluate(t0.translated(x), landmark, sd).value;
    } else {
      const Eigen::Vector3d lo = t0.lower() + x, hi = t0.upper() + x;
      const bool boxesMeet = (lo.array() < landmark.upper().array()).all() && (hi.array() > landmark.lower().array()).all();
      if (boxesMeet) v = in.evaluate(t0.translated(x), landmark, nearest(pairs)).value;
    }
    values[c] = std::isfinite(v) ? std::max(v, 0.0) : 0.0;
    total += values[c];
  }
  if (!(total > 0.0)) throw ZeroMass("relationDensity: the model is 0 at every grid cell");
  for (auto& v : values) v /= total;
  return RelationDensity(grid, std::move(values));
}

}  // namespace loci
