#include "perception/relation_density.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"
#include "geometry/signed_distance.h"
#include "geometry/world_shape.h"

namespace loci {

Eigen::Vector3d DensityGrid::cellSize() const {
  return (upper - lower).cwiseQuotient(
      Eigen::Vector3d(static_cast<double>(resolution[0]), static_cast<double>(resolution[1]), static_cast<double>(resolution[2])));
}

Eigen::Vector3d DensityGrid::cellCentre(std::size_t i, std::size_t j, std::size_t k) const {
  const Eigen::Vector3d step = cellSize();
  return lower + Eigen::Vector3d((static_cast<double>(i) + 0.5) * step.x(), (static_cast<double>(j) + 0.5) * step.y(),
                                 (static_cast<double>(k) + 0.5) * step.z());
}

Eigen::Vector3d DensityGrid::cellCentre(std::size_t flat) const {
  const std::size_t i = flat % resolution[0];
  const std::size_t j = (flat / resolution[0]) % resolution[1];
  const std::size_t k = flat / (resolution[0] * resolution[1]);
  return cellCentre(i, j, k);
}

bool DensityGrid::equals(const DensityGrid& other, double tol) const {
  return resolution == other.resolution && (lower - other.lower).norm() <= tol && (upper - other.upper).norm() <= tol;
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
  if (!grid_.equals(other.grid_, tol)) return false;
  for (std::size_t i = 0; i < values_.size(); ++i)
    if (std::abs(values_[i] - other.values_[i]) > tol) return false;
  return true;
}

namespace {

// The model's value with the trajector's reference point at x (pairs: the signed distance
// of every part pair there). `halfWidth` > 0 averages the distance term over
// [d - halfWidth(n), d + halfWidth(n)] (DensitySampling::CellAverage).
struct CellModel {
  SpatialRelation relation;
  const WorldShape& t0;
  const WorldShape& landmark;
  const PerceptionParams& params;
  OnModel on;
  OnModel onEager;  // negligible = 0: the gate is applied to the averaged term instead
  InModel in;
  Eigen::Vector3d cell;  // the cell size when averaging, else 0

  double halfWidth(const Eigen::Vector3d& n) const { return 0.5 * n.cwiseAbs().dot(cell); }

  double value(const Eigen::Vector3d& x, const std::vector<SignedDistance>& pairs) const {
    const bool average = cell.squaredNorm() > 0;
    if (relation == SpatialRelation::On) {
      const SignedDistance sd = on.contactOf(pairs);
      const double w = halfWidth(sd.normal);
      const double d = average ? on.averagedDistanceTerm(sd.distance - w, sd.distance + w) : on.distanceTerm(sd.distance);
      if (!(d * on.verticalityTerm(sd.normal) >= params.on.negligible)) return 0.0;
      if (!average) return on.evaluate(t0.translated(x), landmark, sd).value;
      const OnTerms t = onEager.evaluate(t0.translated(x), landmark, sd);
      return d * t.stability * t.verticality;
    }
    const Eigen::Vector3d lo = t0.lower() + x, hi = t0.upper() + x;
    const bool boxesMeet = (lo.array() < landmark.upper().array()).all() && (hi.array() > landmark.lower().array()).all();
    if (!boxesMeet) return 0.0;
    const SignedDistance sd = nearest(pairs);
    const InTerms t = in.evaluate(t0.translated(x), landmark, sd);
    if (!average) return t.value;
    const double w = halfWidth(sd.normal);
    return t.containment * in.averagedPenetrationTerm(sd.distance - w, sd.distance + w);
  }
};

OnParams eagerOn(OnParams p) {
  p.negligible = 0.0;
  return p;
}

}  // namespace

RelationDensity relationDensity(SpatialRelation relation, const GeometrySpec& trajectorGeometry,
                                const Eigen::Quaterniond& trajectorOrientation, const WorldShape& landmark,
                                const DensityGrid& grid, const PerceptionParams& params, DensitySampling sampling) {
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

  const CellModel model{relation, t0, landmark, params, OnModel(params.on), OnModel(eagerOn(params.on)),
                        InModel(params.in),
                        sampling == DensitySampling::CellAverage ? grid.cellSize() : Eigen::Vector3d::Zero()};
  std::vector<double> values(grid.size(), 0.0);
  std::vector<SignedDistance> pairs;
  pairs.reserve(differences.size());
  double total = 0.0;
  for (std::size_t c = 0; c < grid.size(); ++c) {
    const Eigen::Vector3d x = grid.cellCentre(c);
    pairs.clear();
    for (const auto& m : differences) pairs.push_back(signedDistanceFromDifference(m, x));
    const double v = model.value(x, pairs);
    values[c] = std::isfinite(v) ? std::max(v, 0.0) : 0.0;
    total += values[c];
  }
  if (!(total > 0.0)) throw ZeroMass("relationDensity: the model is 0 at every grid cell");
  for (auto& v : values) v /= total;
  return RelationDensity(grid, std::move(values));
}

}  // namespace loci
